# The ways to consume rtri, end to end, one per CTest test (tests/consume/CMakeLists.txt):
#   MODE=copy          copy include/rtri.h next to your code and compile (C and C++)
#   MODE=subdir        add_subdirectory(rtri) in a C project
#   MODE=subdir_cxx    add_subdirectory(rtri) in a C++-only project (project(app CXX))
#   MODE=fetch_cxx     FetchContent from a local git repository, C++-only project
#   MODE=find          cmake --install into a prefix, then find_package(rtri) in a
#                      C and in a C++-only project; a version 99 request is refused
#   MODE=pkgconfig     configured for one prefix, installed into another
#                      (cmake --install --prefix P): pkg-config --cflags rtri names
#                      P/include, and a program compiled with it runs
# Run: cmake -DMODE=... -DSRC=<repo> -DOUT=<scratch dir> -DCC=<C compiler>
#            -DCXX=<C++ compiler> -DGEN=<generator> -P consume.cmake
# A part that needs a missing tool prints "SKIPPED: why" (CTest: SKIP_REGULAR_EXPRESSION).
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(_gen -G ${GEN})

function(step label)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "FAIL ${label} (exit ${rc}):\n${out}\n${err}")
  endif()
  message("ok   ${label}")
endfunction()

# app/CMakeLists.txt as LANG (C or CXX) through HOW (subdir, fetch, find); extra -D args after
function(app name lang how)
  set(cc -DCMAKE_CXX_COMPILER=${CXX})
  if(lang STREQUAL "C")
    set(cc -DCMAKE_C_COMPILER=${CC})
  endif()
  step("${name}: configure" ${CMAKE_COMMAND} -S ${SRC}/tests/consume/app -B ${OUT}/${name} ${_gen}
       -DAPP_LANG=${lang} -DHOW=${how} ${cc} ${ARGN})
  step("${name}: build" ${CMAKE_COMMAND} --build ${OUT}/${name})
  step("${name}: run" ${OUT}/${name}/consumer)
endfunction()

if(MODE STREQUAL "copy")
  file(MAKE_DIRECTORY ${OUT}/copy)
  file(COPY ${SRC}/include/rtri.h ${SRC}/tests/consume/main.c ${SRC}/tests/consume/main.cpp DESTINATION ${OUT}/copy)
  step("copy: compile C" ${CC} -std=c99 -O2 ${OUT}/copy/main.c -o ${OUT}/copy/consumer -lm)
  step("copy: run C" ${OUT}/copy/consumer)
  step("copy: compile C++" ${CXX} -std=c++11 -O2 ${OUT}/copy/main.cpp -o ${OUT}/copy/consumer_cxx)
  step("copy: run C++" ${OUT}/copy/consumer_cxx)

elseif(MODE STREQUAL "subdir")
  app(subdir C subdir -DRTRI_SOURCE_DIR=${SRC})

elseif(MODE STREQUAL "subdir_cxx")
  app(subdir_cxx CXX subdir -DRTRI_SOURCE_DIR=${SRC})

elseif(MODE STREQUAL "fetch_cxx")
  find_program(GIT git)
  if(NOT GIT)
    message("SKIPPED: git not installed")
    return()
  endif()
  # a git repository holding what a consumer fetches (the working tree's
  # files, so uncommitted changes are tested too)
  set(repo ${OUT}/rtri.git-src)
  file(MAKE_DIRECTORY ${repo})
  file(COPY ${SRC}/CMakeLists.txt ${SRC}/LICENSE ${SRC}/include ${SRC}/cmake DESTINATION ${repo})
  set(g ${GIT} -C ${repo} -c user.name=rtri-test -c user.email=test@invalid -c init.defaultBranch=main)
  step("fetch: git init" ${g} init -q)
  step("fetch: git add" ${g} add -A)
  step("fetch: git commit" ${g} commit -q -m "rtri for the FetchContent test")
  app(fetch_cxx CXX fetch -DRTRI_GIT_URL=file://${repo} -DRTRI_GIT_TAG=main)

elseif(MODE STREQUAL "find" OR MODE STREQUAL "pkgconfig")
  if(MODE STREQUAL "find")
    set(configured ${OUT}/prefix)
    set(prefix ${OUT}/prefix)
  else()
    # the prefix given at install time differs from the configured one
    set(configured ${OUT}/configured-prefix-never-used)
    set(prefix ${OUT}/prefix-at-install)
  endif()
  step("install: configure" ${CMAKE_COMMAND} -S ${SRC} -B ${OUT}/rtri-build ${_gen}
       -DRTRI_BUILD_TESTS=OFF -DRTRI_BUILD_BENCH=OFF -DRTRI_BUILD_EXAMPLES=OFF -DRTRI_INSTALL=ON
       -DCMAKE_INSTALL_PREFIX=${configured})
  step("install: cmake --install --prefix" ${CMAKE_COMMAND} --install ${OUT}/rtri-build --prefix ${prefix})
  if(NOT EXISTS ${prefix}/include/rtri.h OR (NOT configured STREQUAL prefix AND EXISTS ${configured}))
    message(FATAL_ERROR "FAIL install: rtri.h not in ${prefix}/include, or something went to ${configured}")
  endif()
  if(MODE STREQUAL "find")
    app(find_c C find -DCMAKE_PREFIX_PATH=${prefix})
    app(find_cxx CXX find -DCMAKE_PREFIX_PATH=${prefix})
    # the version file refuses an incompatible major version
    file(MAKE_DIRECTORY ${OUT}/badver)
    file(WRITE ${OUT}/badver/CMakeLists.txt "cmake_minimum_required(VERSION 3.20)\nproject(v NONE)\nfind_package(rtri 99 CONFIG)\nif(rtri_FOUND)\n  message(FATAL_ERROR \"rtri 99 must not be found\")\nendif()\n")
    step("find_package: version 99 refused" ${CMAKE_COMMAND} -S ${OUT}/badver -B ${OUT}/badver/b -DCMAKE_PREFIX_PATH=${prefix})
  else()
    find_program(PKGCONF NAMES pkg-config pkgconf)
    if(NOT PKGCONF)
      message("SKIPPED: pkg-config not installed")
      return()
    endif()
    set(ENV{PKG_CONFIG_PATH} ${prefix}/share/pkgconfig)
    set(ENV{PKG_CONFIG_LIBDIR} ${prefix}/share/pkgconfig)
    execute_process(COMMAND ${PKGCONF} --cflags rtri OUTPUT_VARIABLE cflags RESULT_VARIABLE rc
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${PKGCONF} --libs rtri OUTPUT_VARIABLE libs OUTPUT_STRIP_TRAILING_WHITESPACE)
    string(REGEX REPLACE "^-I" "" incdir "${cflags}")
    get_filename_component(incdir "${incdir}" REALPATH)
    get_filename_component(want "${prefix}/include" REALPATH)
    if(NOT rc EQUAL 0 OR NOT incdir STREQUAL want)
      message(FATAL_ERROR "FAIL pkg-config --cflags rtri gave '${cflags}' (${incdir}), want -I${want}")
    endif()
    message("ok   pkg-config --cflags rtri: ${cflags} = -I${want}")
    separate_arguments(cflags UNIX_COMMAND "${cflags}")
    separate_arguments(libs UNIX_COMMAND "${libs}")
    step("pkg-config: compile" ${CC} -std=c99 ${cflags} ${SRC}/tests/consume/main.c -o ${OUT}/consumer ${libs})
    step("pkg-config: run" ${OUT}/consumer)
  endif()
else()
  message(FATAL_ERROR "unknown MODE '${MODE}'")
endif()
message("consume ${MODE}: passed")
