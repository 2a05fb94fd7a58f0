# examples/render.c (issue 4): ray-cast a mesh to a PPM or PNG image.
add_executable(render ${CMAKE_CURRENT_LIST_DIR}/render.c)
target_link_libraries(render PRIVATE rtri::rtri rtri_dev_flags)
set_target_properties(render PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
# -t N (several threads) where the platform has POSIX threads
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads QUIET)
if(Threads_FOUND AND CMAKE_USE_PTHREADS_INIT)
  target_link_libraries(render PRIVATE Threads::Threads)
  target_compile_definitions(render PRIVATE RTRI_RENDER_THREADS)
endif()

if(RTRI_BUILD_TESTS)
  set(_rtri_spot ${PROJECT_SOURCE_DIR}/data/meshes/spot.obj) # in the repository
  if(EXISTS ${_rtri_spot})
    # The check reads the PPM back and counts pixels that differ from the
    # background grey (40,40,40): the image must show the mesh, and not only it.
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/render_check.cmake [=[
string(REPLACE "|" ";" EMU "${EMU}") # cross builds: the emulator, e.g. qemu-aarch64|-L|<sysroot>
execute_process(COMMAND ${EMU} ${RENDER} ${MESH} ${OUT} ${ROUTINE} 32 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "render exited with ${rc}")
endif()
file(READ ${OUT} hex HEX)
string(LENGTH "${hex}" n)
# header "P6\n32 32\n255\n" is 13 bytes = 26 hex digits; 32*32 pixels follow
math(EXPR want "26 + 32 * 32 * 6")
if(NOT n EQUAL want)
  message(FATAL_ERROR "${OUT}: ${n} hex digits, expected ${want}")
endif()
string(SUBSTRING "${hex}" 26 -1 px)
string(REGEX MATCHALL "[0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f]" pixels "${px}")
list(LENGTH pixels total)
list(FILTER pixels EXCLUDE REGEX "^282828$")
list(LENGTH pixels lit)
message("${OUT}: ${lit} of ${total} pixels show the mesh")
if(lit LESS 50 OR lit EQUAL total)
  message(FATAL_ERROR "the image is empty or has no background (${lit} of ${total} pixels lit)")
endif()
]=])
    string(REPLACE ";" "|" _rtri_emu "${CMAKE_CROSSCOMPILING_EMULATOR}")
    foreach(_r moller plane watertight)
      add_test(NAME example_render_${_r}
               COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:render> "-DEMU=${_rtri_emu}" -DMESH=${_rtri_spot}
                       -DOUT=${CMAKE_CURRENT_BINARY_DIR}/render_spot_${_r}.ppm -DROUTINE=${_r}
                       -P ${CMAKE_CURRENT_BINARY_DIR}/render_check.cmake)
    endforeach()
  else()
    message(FATAL_ERROR "rtri: ${_rtri_spot} is missing from the source tree")
  endif()
  # an output format it cannot write is refused, not replaced by PPM
  add_test(NAME example_render_bad_format
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:render> -DARGS=${_rtri_spot}|${CMAKE_CURRENT_BINARY_DIR}/out.jpg
                   "-DEMU=${_rtri_emu}" -DRC=2 "-DMATCH=must end in .ppm or .png"
                   -P ${PROJECT_SOURCE_DIR}/bench/expect_exit.cmake)
endif()
