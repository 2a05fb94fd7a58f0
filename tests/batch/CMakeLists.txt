# Batch routines (issue 5): every batch query against the scalar routine in a
# loop, float and double, in three builds:
#   test_batch_{f,d}         default flags, no FMA contraction: bitwise equal
#   test_batch_native_{f,d}  -march=native (the AVX2 path here), no contraction: bitwise equal
#   test_batch_nosimd_{f,d}  -march=native -DRTRI_NO_SIMD: the portable path, vectorized
#                            by the compiler for the same machine: bitwise equal
#   test_batch_fma_{f,d}     -march=native -ffp-contract=fast: the watertight batch
#                            bitwise equal and leak-free; Moller/plane differences printed
include(CheckCCompilerFlag)
check_c_compiler_flag(-ffp-contract=off RTRI_BATCH_HAS_FP_CONTRACT)
check_c_compiler_flag(-march=native RTRI_BATCH_HAS_MARCH_NATIVE)

# spot.obj and fandisk.obj (closed): leak test, when the loader and meshes exist
set(RTRI_BATCH_MESH_DIR ${PROJECT_SOURCE_DIR}/../shared/meshes)
if(EXISTS ${PROJECT_SOURCE_DIR}/tools/mesh.h AND EXISTS ${RTRI_BATCH_MESH_DIR}/spot.obj)
  set(RTRI_BATCH_MESHES ON)
else()
  set(RTRI_BATCH_MESHES OFF)
  message(STATUS "rtri batch tests: tools/mesh.h or ${RTRI_BATCH_MESH_DIR} missing, real-mesh leak test skipped")
endif()

function(rtri_batch_test name prec)
  add_executable(${name} test_batch.c)
  target_link_libraries(${name} PRIVATE rtri::rtri rtri_dev_flags)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(${name} PRIVATE RTRI_TEST_PRECISION_${prec})
  target_compile_options(${name} PRIVATE ${ARGN})
  if(RTRI_BATCH_MESHES)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE "RTRI_TEST_MESH_DIR=\"${RTRI_BATCH_MESH_DIR}\"")
  endif()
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
    rtri_batch_test(test_batch_nosimd_${p} ${p} -march=native -ffp-contract=off)
    target_compile_definitions(test_batch_nosimd_${p} PRIVATE RTRI_NO_SIMD)
    rtri_batch_test(test_batch_fma_${p} ${p} -march=native -ffp-contract=fast)
    target_compile_definitions(test_batch_fma_${p} PRIVATE RTRI_TEST_CONTRACTED)
  else()
    message(STATUS "rtri batch tests: -march=native or -ffp-contract not supported, native/fma variants skipped")
  endif()
  # RTRI_LONG_TESTS: 20 times the rays, on the best path for this machine
  if(RTRI_LONG_TESTS AND RTRI_BATCH_HAS_MARCH_NATIVE AND RTRI_BATCH_HAS_FP_CONTRACT)
    rtri_batch_test(test_batch_long_${p} ${p} -march=native -ffp-contract=off)
    target_compile_definitions(test_batch_long_${p} PRIVATE RTRI_TEST_SCALE=20)
  endif()
endforeach()
