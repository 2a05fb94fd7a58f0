# Batch benchmark (issue 5): bench/batch_bench.c + bench/batch_glm.cpp.
# Include from bench/CMakeLists.txt with
#   include(${CMAKE_CURRENT_SOURCE_DIR}/batch.cmake)
# Builds two programs, each timing rtri's batch queries against the scalar
# routines in a loop and GLM's glm::intersectRayTriangle loop in the same
# process, and checking every batch answer against the scalar loop:
#   rtri_batch_bench           -O3 -march=native (when the compiler has it)
#   rtri_batch_bench_portable  -O2, no -march, RTRI_NO_SIMD (the portable path)
# Both use -ffp-contract=off, so the check can demand bitwise equality (with
# contraction gcc fuses the same scalar source differently at different
# inlining sites; see tests/batch).  CTest runs each with --quick as a
# correctness smoke test (no timing is judged).  Needs GLM (CMake package glm).
if(NOT glm_FOUND)
  find_package(glm CONFIG QUIET)
endif()
if(NOT glm_FOUND)
  message(STATUS "rtri batch bench: GLM not found, rtri_batch_bench not built")
  return()
endif()
include(CheckCCompilerFlag)
check_c_compiler_flag(-march=native RTRI_BB_HAS_MARCH_NATIVE)
check_c_compiler_flag(-ffp-contract=off RTRI_BB_HAS_FP_CONTRACT)

function(rtri_batch_bench_target name)
  add_executable(${name} ${CMAKE_CURRENT_LIST_DIR}/batch_bench.c ${CMAKE_CURRENT_LIST_DIR}/batch_glm.cpp)
  target_link_libraries(${name} PRIVATE rtri::rtri rtri_dev_flags glm::glm)
  set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                           CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON)
  set(flags ${ARGN})
  if(RTRI_BB_HAS_FP_CONTRACT)
    list(APPEND flags -ffp-contract=off)
  endif()
  target_compile_options(${name} PRIVATE ${flags})
  string(REPLACE ";" " " fstr "${flags}")
  target_compile_definitions(${name} PRIVATE "RTRI_BB_FLAGS=\"${fstr}\"")
  if(RTRI_BUILD_TESTS)
    add_test(NAME ${name}_quick COMMAND ${name} --quick)
  endif()
endfunction()

if(RTRI_BB_HAS_MARCH_NATIVE)
  rtri_batch_bench_target(rtri_batch_bench -O3 -march=native)
else()
  rtri_batch_bench_target(rtri_batch_bench -O3)
endif()
rtri_batch_bench_target(rtri_batch_bench_portable -O2)
target_compile_definitions(rtri_batch_bench_portable PRIVATE RTRI_NO_SIMD)
