# The three ways to consume rtri, end to end:
#   1. copy include/rtri.h next to your code and compile;
#   2. add_subdirectory(rtri) in your CMake project;
#   3. install rtri, then find_package(rtri) (and pkg-config).
# Run: cmake -DSRC=<repo> -DOUT=<scratch dir> -DCC=<C compiler> -DGEN=<generator> -P consume.cmake
set(failures 0)
set(runs 0)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

macro(step label)
  math(EXPR runs "${runs} + 1")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    math(EXPR failures "${failures} + 1")
    message("FAIL ${label}: ${out} ${err}")
  else()
    message("ok   ${label}")
  endif()
endmacro()

# 1. copy the header
file(MAKE_DIRECTORY ${OUT}/copy)
file(COPY ${SRC}/include/rtri.h ${SRC}/tests/consume/main.c DESTINATION ${OUT}/copy)
step("copy: compile" ${CC} -std=c99 -O2 ${OUT}/copy/main.c -o ${OUT}/copy/consumer -lm)
step("copy: run" ${OUT}/copy/consumer)

# 2. add_subdirectory
step("subdir: configure" ${CMAKE_COMMAND} -S ${SRC}/tests/consume/subdir -B ${OUT}/subdir -G ${GEN}
     -DRTRI_SOURCE_DIR=${SRC} -DCMAKE_C_COMPILER=${CC})
step("subdir: build" ${CMAKE_COMMAND} --build ${OUT}/subdir)
step("subdir: run" ${OUT}/subdir/consumer)

# 3. install into a temporary prefix, then find_package
step("install: configure" ${CMAKE_COMMAND} -S ${SRC} -B ${OUT}/rtri-build -G ${GEN}
     -DRTRI_BUILD_TESTS=OFF -DRTRI_BUILD_BENCH=OFF -DRTRI_BUILD_EXAMPLES=OFF -DRTRI_INSTALL=ON
     -DCMAKE_INSTALL_PREFIX=${OUT}/prefix -DCMAKE_C_COMPILER=${CC})
step("install: install" ${CMAKE_COMMAND} --install ${OUT}/rtri-build)
step("find_package: configure" ${CMAKE_COMMAND} -S ${SRC}/tests/consume/findpkg -B ${OUT}/findpkg -G ${GEN}
     -DCMAKE_PREFIX_PATH=${OUT}/prefix -DCMAKE_C_COMPILER=${CC})
step("find_package: build" ${CMAKE_COMMAND} --build ${OUT}/findpkg)
step("find_package: run" ${OUT}/findpkg/consumer)
# the version file refuses an incompatible major version
file(MAKE_DIRECTORY ${OUT}/badver)
file(WRITE ${OUT}/badver/CMakeLists.txt "cmake_minimum_required(VERSION 3.20)\nproject(v NONE)\nfind_package(rtri 99 CONFIG)\nif(rtri_FOUND)\n  message(FATAL_ERROR \"rtri 99 must not be found\")\nendif()\n")
step("find_package: version 99 refused" ${CMAKE_COMMAND} -S ${OUT}/badver -B ${OUT}/badver/b -DCMAKE_PREFIX_PATH=${OUT}/prefix)
# pkg-config
find_program(PKGCONF pkg-config)
if(PKGCONF)
  set(ENV{PKG_CONFIG_PATH} ${OUT}/prefix/share/pkgconfig)
  execute_process(COMMAND ${PKGCONF} --cflags rtri OUTPUT_VARIABLE pc_cflags RESULT_VARIABLE pcrc OUTPUT_STRIP_TRAILING_WHITESPACE)
  math(EXPR runs "${runs} + 1")
  if(pcrc EQUAL 0 AND pc_cflags STREQUAL "-I${OUT}/prefix/include")
    message("ok   pkg-config: ${pc_cflags}")
  else()
    math(EXPR failures "${failures} + 1")
    message("FAIL pkg-config --cflags rtri gave '${pc_cflags}'")
  endif()
else()
  message("skip pkg-config: not installed")
endif()

math(EXPR passed "${runs} - ${failures}")
message("consume: ${passed} passed, ${failures} failed")
if(failures GREATER 0)
  message(FATAL_ERROR "consume test failed")
endif()
