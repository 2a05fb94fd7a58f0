cmake_minimum_required(VERSION 3.20)

# The version lives in one place: the header.
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/include/rtri.h" _rtri_ver REGEX "^#define RTRI_VERSION_(MAJOR|MINOR|PATCH) ")
string(REGEX REPLACE ".*MAJOR ([0-9]+).*MINOR ([0-9]+).*PATCH ([0-9]+).*" "\\1.\\2.\\3" _rtri_ver "${_rtri_ver}")

# No language: the library is a header, and a C++-only project that adds it
# (add_subdirectory, FetchContent) must not need a C compiler.  The tests,
# bench and examples enable C and C++ below.
project(rtri VERSION ${_rtri_ver} DESCRIPTION "Ray-triangle intersection in one header" LANGUAGES NONE)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(RTRI_TOP_LEVEL ON)
else()
  set(RTRI_TOP_LEVEL OFF)
endif()

option(RTRI_BUILD_TESTS "Build the tests" ${RTRI_TOP_LEVEL})
option(RTRI_BUILD_BENCH "Build the bench binary" ${RTRI_TOP_LEVEL})
option(RTRI_BUILD_EXAMPLES "Build the examples" ${RTRI_TOP_LEVEL})
option(RTRI_INSTALL "Generate install rules" ${RTRI_TOP_LEVEL})
option(RTRI_SANITIZE "Build tests, bench and examples with -fsanitize=address,undefined" OFF)
option(RTRI_WERROR "Treat warnings as errors in tests, bench and examples" OFF)
option(RTRI_LONG_TESTS "Run the long stress tests (millions of cases) in CTest" OFF)

# Top level, C is ours to enable (GNUInstallDirs wants a language); as a
# subproject the parent's languages are used and none is added.
if(RTRI_TOP_LEVEL)
  enable_language(C)
endif()
include(GNUInstallDirs)

add_library(rtri INTERFACE)
add_library(rtri::rtri ALIAS rtri)
target_include_directories(rtri INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# No compile feature: c_std_99 would make CMake demand a C compiler of
# C++-only consumers; every supported compiler's default is C99 or later
# (C11/C17) and C++11 or later, which is all the header needs.
# sqrt, fabs and fma come from the C maths library (libm, part of libc on
# Windows and macOS).
if(UNIX AND NOT APPLE)
  target_link_libraries(rtri INTERFACE m)
endif()

if(RTRI_INSTALL)
  include(CMakePackageConfigHelpers)
  install(FILES include/rtri.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS rtri EXPORT rtriTargets)
  install(EXPORT rtriTargets NAMESPACE rtri:: DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/rtri)
  configure_package_config_file(cmake/rtriConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/rtriConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/rtri)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rtriConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rtriConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/rtriConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/rtri)
  # rtri.pc finds its prefix from its own location (${pcfiledir}), so it is
  # right for any prefix given at install time (cmake --install --prefix P)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_DATADIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
    message(FATAL_ERROR "rtri: CMAKE_INSTALL_DATADIR and CMAKE_INSTALL_INCLUDEDIR must be relative for a relocatable rtri.pc")
  endif()
  file(RELATIVE_PATH RTRI_PC_TO_PREFIX /p/${CMAKE_INSTALL_DATADIR}/pkgconfig /p)
  configure_file(cmake/rtri.pc.in ${CMAKE_CURRENT_BINARY_DIR}/rtri.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rtri.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)
endif()

if(RTRI_BUILD_TESTS OR RTRI_BUILD_BENCH OR RTRI_BUILD_EXAMPLES)
  enable_language(C)
  enable_language(CXX)
  find_library(RTRI_LIBM m) # for the programs that use tools/ without rtri::rtri
  # Meshes: data/meshes (in the repository: spot.obj) and generated ones
  # (tools/gen_mesh.h) are all that any test, bench section or doc needs;
  # RTRI_MESH_DIR, a folder of more meshes, only adds rows and checks; empty
  # unless given (no folder outside the clone is looked for)
  set(RTRI_DATA_MESHES ${PROJECT_SOURCE_DIR}/data/meshes)
  set(RTRI_MESH_DIR "" CACHE PATH
      "a folder of extra meshes (fandisk.obj, stanford-bunny.obj, ...) for tests and bench; empty: none")
  if(RTRI_MESH_DIR)
    message(STATUS "rtri: extra meshes from ${RTRI_MESH_DIR}")
  else()
    message(STATUS "rtri: no RTRI_MESH_DIR: tests and bench use data/meshes and generated meshes")
  endif()
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  # Warnings and sanitizers for our own programs, in one interface target.
  add_library(rtri_dev_flags INTERFACE)
  if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(rtri_dev_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
    if(RTRI_WERROR)
      target_compile_options(rtri_dev_flags INTERFACE -Werror)
    endif()
    if(RTRI_SANITIZE)
      # -O1 (after the Debug preset's -O0): every check stays, and the
      # intrinsics are inlined instead of instrumented calls; at -O0 the BVH
      # tests alone took 15-268 s each and the suite ~10 minutes of CI
      target_compile_options(rtri_dev_flags INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1)
      target_link_options(rtri_dev_flags INTERFACE -fsanitize=address,undefined)
    endif()
  endif()
  # fewer brute-force comparisons where each costs 10-100x (tests/bvh/test_bvh.c)
  if(RTRI_SANITIZE OR CMAKE_CROSSCOMPILING_EMULATOR)
    target_compile_definitions(rtri_dev_flags INTERFACE RTRI_TEST_FEWER_RAYS)
  endif()
  find_package(glm CONFIG QUIET)
  # Embree (3 or 4) for the bench and the accuracy peers: target rtri_embree
  include(cmake/rtri_embree.cmake)
endif()

if(RTRI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RTRI_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(RTRI_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
