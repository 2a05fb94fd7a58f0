# The contract at every scale (issue 11, part 3): the seed's examples scaled
# by 10^k and 2^k through every routine, the batch and the BVH, f and d.
# The batch and the BVH must give the scalar routine's bits: no contraction
# into FMA (gcc's default on every aarch64 target fuses the same source
# differently at different inlining sites).
check_c_compiler_flag(-ffp-contract=off RTRI_SCALE_HAS_FP_CONTRACT)
foreach(p f d)
  rtri_add_test(test_scale_${p} test_scale.c)
  target_compile_definitions(test_scale_${p} PRIVATE RTRI_TEST_PRECISION_${p})
  target_include_directories(test_scale_${p} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  if(RTRI_SCALE_HAS_FP_CONTRACT)
    target_compile_options(test_scale_${p} PRIVATE -ffp-contract=off)
  endif()
endforeach()
