# The BVH (issue 10) against the brute-force watertight batch, float and
# double, in the builds whose box and leaf tests differ:
#   test_bvh_{f,d}         default flags (x86-64: SSE2, the portable C loops)
#   test_bvh_native_{f,d}  -march=native (the AVX2 box and leaf tests here)
#   test_bvh_nosimd_{f,d}  -march=native -DRTRI_NO_SIMD (portable, vectorized by the compiler)
#   test_bvh_fma_{f,d}     -march=native -ffp-contract=fast (the filters under gcc's contraction)
#   test_bvh_avx2_{f,d}    -mavx2 -mfma (x86-64 hosts): the AVX2 forms whatever native is
#   test_bvh_avx512_{f,d}  -mavx512f -mavx512vl: the AVX-512 forms (double node in one
#                          __m512d, mask compares); test_bvh_avx512f_{f,d}: -mavx512f
#                          alone (float node and leaves in their AVX2 forms).  Through
#                          cpu_gate: SKIPPED where the CPU lacks the instructions
# Each also traces one tree from four threads where pthreads exist.
# fuzz_bvh_replay runs the seed corpus (and saved crash inputs) through the
# libFuzzer target; `tests/fuzz/run_fuzz.sh bvh` fuzzes (CI does, bounded).
find_package(Threads)
check_c_compiler_flag(-ffp-contract=off RTRI_BVH_HAS_FP_CONTRACT)
function(rtri_bvh_test name precision)
  add_executable(${name} test_bvh.c)
  target_link_libraries(${name} PRIVATE rtri::rtri rtri_dev_flags)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE RTRI_TEST_PRECISION_${precision}
                             "RTRI_TEST_SPOT=\"${RTRI_DATA_MESHES}/spot.obj\"")
  # bitwise comparison with the batch: no contraction (aarch64 gcc's default)
  if(RTRI_BVH_HAS_FP_CONTRACT)
    target_compile_options(${name} PRIVATE -ffp-contract=off)
  endif()
  if(CMAKE_USE_PTHREADS_INIT)
    target_compile_definitions(${name} PRIVATE RTRI_TEST_THREADS)
    target_link_libraries(${name} PRIVATE Threads::Threads)
  endif()
  target_compile_options(${name} PRIVATE ${ARGN})
  rtri_gated_test(${name} "${RTRI_BVH_GATE}")
endfunction()
foreach(p f d)
  rtri_bvh_test(test_bvh_${p} ${p})
  if(RTRI_NATIVE_FLAGS)
    rtri_bvh_test(test_bvh_native_${p} ${p} ${RTRI_NATIVE_FLAGS})
    rtri_bvh_test(test_bvh_nosimd_${p} ${p} ${RTRI_NATIVE_FLAGS} -DRTRI_NO_SIMD)
    # gcc fusing a*b+c into FMAs wherever it likes (its GNU-mode default on
    # such a target): the filters must stay conservative for any fusing, so
    # the BVH still returns the batch's answers (both confirm with the same
    # scalar test)
    if(RTRI_HAS_NATIVE_CONTRACT)
      rtri_bvh_test(test_bvh_fma_${p} ${p} ${RTRI_NATIVE_FLAGS} -ffp-contract=fast -DRTRI_TEST_CONTRACTED)
    endif()
  endif()
  if(RTRI_ISA_TESTS)
    if(RTRI_HAS_AVX2_FLAGS)
      set(RTRI_BVH_GATE avx2)
      rtri_bvh_test(test_bvh_avx2_${p} ${p} ${RTRI_AVX2_FLAGS})
    endif()
    if(RTRI_HAS_AVX512_FLAGS)
      set(RTRI_BVH_GATE avx512vl)
      rtri_bvh_test(test_bvh_avx512_${p} ${p} ${RTRI_AVX512_FLAGS})
      set(RTRI_BVH_GATE avx512f)
      rtri_bvh_test(test_bvh_avx512f_${p} ${p} -mavx512f)
    endif()
    unset(RTRI_BVH_GATE)
  endif()
endforeach()

file(GLOB RTRI_BVH_CORPUS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/*)
add_executable(fuzz_bvh_replay fuzz_bvh.c)
target_compile_definitions(fuzz_bvh_replay PRIVATE RTRI_FUZZ_REPLAY)
target_link_libraries(fuzz_bvh_replay PRIVATE rtri::rtri rtri_dev_flags)
if(RTRI_BVH_HAS_FP_CONTRACT)
  target_compile_options(fuzz_bvh_replay PRIVATE -ffp-contract=off)
endif()
add_test(NAME fuzz_bvh_replay COMMAND fuzz_bvh_replay ${RTRI_BVH_CORPUS})

# The box test conservative for the exact ray (GMP's rationals), in each of
# its forms: test_boxes_{f,d} default flags (the portable loop: RAISED),
# _native (x86-64 -march=native: RAISED, SCALED, FUSED), _nofma (-mavx2
# alone: RAISED and SCALED; through cpu_gate).
find_path(RTRI_BOXES_GMP_INCLUDE gmp.h)
find_library(RTRI_BOXES_GMP_LIB gmp)
if(RTRI_BOXES_GMP_INCLUDE AND RTRI_BOXES_GMP_LIB)
  function(rtri_box_test name precision)
    add_executable(${name} test_boxes.c)
    target_link_libraries(${name} PRIVATE rtri::rtri rtri_dev_flags ${RTRI_BOXES_GMP_LIB})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${RTRI_BOXES_GMP_INCLUDE})
    target_compile_definitions(${name} PRIVATE RTRI_TEST_PRECISION_${precision})
    target_compile_options(${name} PRIVATE ${ARGN})
    if(RTRI_LIBM)
      target_link_libraries(${name} PRIVATE m)
    endif()
    rtri_gated_test(${name} "${RTRI_BOX_GATE}")
  endfunction()
  foreach(p f d)
    rtri_box_test(test_boxes_${p} ${p})
    if(RTRI_NATIVE_FLAGS)
      rtri_box_test(test_boxes_native_${p} ${p} ${RTRI_NATIVE_FLAGS})
    endif()
    if(RTRI_ISA_TESTS)
      set(RTRI_BOX_GATE avx2)
      rtri_box_test(test_boxes_nofma_${p} ${p} -mavx2)
      unset(RTRI_BOX_GATE)
    endif()
  endforeach()
else()
  message(STATUS "rtri bvh: GMP not found (Debian: libgmp-dev): test_boxes (the box test against exact arithmetic) is not built")
endif()
