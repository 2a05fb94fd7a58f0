cmake_minimum_required(VERSION 3.20)

# The version lives in one place: the header.
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/include/rtri.h" _rtri_ver REGEX "^#define RTRI_VERSION_(MAJOR|MINOR|PATCH) ")
string(REGEX REPLACE ".*MAJOR ([0-9]+).*MINOR ([0-9]+).*PATCH ([0-9]+).*" "\\1.\\2.\\3" _rtri_ver "${_rtri_ver}")

project(rtri VERSION ${_rtri_ver} DESCRIPTION "Ray-triangle intersection in one header" LANGUAGES C)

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

include(GNUInstallDirs)

add_library(rtri INTERFACE)
add_library(rtri::rtri ALIAS rtri)
target_include_directories(rtri INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(rtri INTERFACE c_std_99)
# sqrt, fabs and fma come from the C maths library
find_library(RTRI_LIBM m)
if(RTRI_LIBM)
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
  configure_file(cmake/rtri.pc.in ${CMAKE_CURRENT_BINARY_DIR}/rtri.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rtri.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)
endif()

if(RTRI_BUILD_TESTS OR RTRI_BUILD_BENCH OR RTRI_BUILD_EXAMPLES)
  enable_language(CXX)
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
      target_compile_options(rtri_dev_flags INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
      target_link_options(rtri_dev_flags INTERFACE -fsanitize=address,undefined)
    endif()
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
