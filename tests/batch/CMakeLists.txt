# Batch routines (issue 5): every batch query against the scalar routine in a
# loop, float and double, in three builds:
#   test_batch_{f,d}         default flags, no FMA contraction: bitwise equal
#   test_batch_native_{f,d}  -march=native (AVX2 lanes here), no contraction: bitwise equal
#   test_batch_fma_{f,d}     -march=native -ffp-contract=fast: the watertight batch
#                            bitwise equal and leak-free; Moller/plane differences printed
include(CheckCCompilerFlag)
check_c_compiler_flag(-ffp-contract=off RTRI_BATCH_HAS_FP_CONTRACT)
check_c_compiler_flag(-march=native RTRI_BATCH_HAS_MARCH_NATIVE)

function(rtri_batch_test name prec)
  add_executable(${name} test_batch.c)
  target_link_libraries(${name} PRIVATE rtri::rtri rtri_dev_flags)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(${name} PRIVATE RTRI_TEST_PRECISION_${prec})
  target_compile_options(${name} PRIVATE ${ARGN})
  add_test(NAME ${name} COMMAND ${name})
endfunction()

foreach(p f d)
  if(RTRI_BATCH_HAS_FP_CONTRACT)
    rtri_batch_test(test_batch_${p} ${p} -ffp-contract=off)
  else()
    rtri_batch_test(test_batch_${p} ${p})
  endif()
  if(RTRI_BATCH_HAS_MARCH_NATIVE AND RTRI_BATCH_HAS_FP_CONTRACT)
    rtri_batch_test(test_batch_native_${p} ${p} -march=native -ffp-contract=off)
    rtri_batch_test(test_batch_fma_${p} ${p} -march=native -ffp-contract=fast)
    target_compile_definitions(test_batch_fma_${p} PRIVATE RTRI_TEST_CONTRACTED)
  else()
    message(STATUS "rtri batch tests: -march=native or -ffp-contract not supported, native/fma variants skipped")
  endif()
endforeach()
