# The contract at every scale (issue 11, part 3): the seed's examples scaled
# by 10^k and 2^k through every routine, the batch and the BVH, f and d.
foreach(p f d)
  rtri_add_test(test_scale_${p} test_scale.c)
  target_compile_definitions(test_scale_${p} PRIVATE RTRI_TEST_PRECISION_${p})
  target_include_directories(test_scale_${p} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
endforeach()
