# Batch routines (issue 5): every batch query against the scalar routine in a
# loop, float and double, in several builds:
#   test_batch_{f,d}         default flags, no FMA contraction: bitwise equal
#   test_batch_native_{f,d}  -march=native (the AVX2 path here), no contraction: bitwise equal
#   test_batch_nosimd_{f,d}  -march=native -DRTRI_NO_SIMD: the portable path, vectorized
#                            by the compiler for the same machine: bitwise equal
#   test_batch_fma_{f,d}     -march=native -ffp-contract=fast: the watertight batch
#                            bitwise equal and leak-free; Moller/plane differences printed
#   test_batch_clang_{f,d}   clang -march=native, clang's default contraction: bitwise equal
#   test_batch_avx2_{f,d}    -mavx2 -mfma (x86-64 hosts): the AVX2 path whatever native is
#   test_batch_avx512_{f,d}  -mavx512f -mavx512vl: the AVX-512 path; with _fma_,
#                            -ffp-contract=fast as test_batch_fma.  Both run through
#                            cpu_gate: SKIPPED where the CPU lacks the instructions
# "-march=native" stands for RTRI_NATIVE_FLAGS (tests/CMakeLists.txt): when
# cross-compiling, RTRI_TARGET_FLAGS, empty by default, and then the native
# variant is the default one and is left out (aarch64: the default build
# takes the NEON path).  Each build checks that it was compiled for the path
# its flags call for (RTRI_BATCH_PATH, see rtri_batch_expected_path), so a
# silent fallback to the portable loops fails.
include(CheckCCompilerFlag)
include(CheckCSourceCompiles)
check_c_compiler_flag(-ffp-contract=off RTRI_BATCH_HAS_FP_CONTRACT)
if(RTRI_NATIVE_FLAGS)
  string(REPLACE ";" " " _rtri_batch_native "${RTRI_NATIVE_FLAGS}")
  check_c_compiler_flag("${_rtri_batch_native}" RTRI_BATCH_HAS_NATIVE)
else()
  set(RTRI_BATCH_HAS_NATIVE ON) # the target's baseline: no flag to check
endif()

# The path rtri.h must pick under these flags, decided from the target, not
# from the header: "neon" on every aarch64 target (NEON is part of its
# baseline), "avx512" where the flags make the compiler define __AVX512F__,
# else "avx2" where they make it define __AVX2__,
# otherwise and with RTRI_NO_SIMD (nosimd ON) "portable".
function(rtri_batch_expected_path out nosimd)
  if(nosimd)
    set(path portable)
  elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|ARM64)$")
    set(path neon)
  else()
    string(REPLACE ";" " " CMAKE_REQUIRED_FLAGS "${ARGN}")
    string(MAKE_C_IDENTIFIER "RTRI_BATCH_AVX512 ${CMAKE_REQUIRED_FLAGS}" var512)
    check_c_source_compiles("#ifndef __AVX512F__\n#error no AVX-512F\n#endif\nint main(void) { return 0; }" ${var512})
    string(MAKE_C_IDENTIFIER "RTRI_BATCH_AVX2 ${CMAKE_REQUIRED_FLAGS}" var)
    check_c_source_compiles("#ifndef __AVX2__\n#error no AVX2\n#endif\nint main(void) { return 0; }" ${var})
    if(${var512})
      set(path avx512)
    elseif(${var})
      set(path avx2)
    else()
      set(path portable)
    endif()
  endif()
  set(${out} ${path} PARENT_SCOPE)
endfunction()

# spot.obj (data/meshes, in every clone) and fandisk.obj (RTRI_MESH_DIR, when
# there), closed: leak test, when the loader exists
if(EXISTS ${PROJECT_SOURCE_DIR}/tools/mesh.h AND EXISTS ${RTRI_DATA_MESHES}/spot.obj)
  set(RTRI_BATCH_MESHES ON)
else()
  set(RTRI_BATCH_MESHES OFF)
  message(STATUS "rtri batch tests: tools/mesh.h or ${RTRI_DATA_MESHES}/spot.obj missing, real-mesh leak test skipped")
endif()

# rtri_batch_test(<name> <f|d> <nosimd ON|OFF> <compile flags...>)
function(rtri_batch_test name prec nosimd)
  add_executable(${name} test_batch.c)
  target_link_libraries(${name} PRIVATE rtri::rtri rtri_dev_flags)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(${name} PRIVATE RTRI_TEST_PRECISION_${prec})
  if(nosimd)
    target_compile_definitions(${name} PRIVATE RTRI_NO_SIMD)
  endif()
  rtri_batch_expected_path(path ${nosimd} ${ARGN})
  target_compile_definitions(${name} PRIVATE "RTRI_TEST_EXPECT_PATH=\"${path}\"")
  target_compile_options(${name} PRIVATE ${ARGN})
  if(RTRI_BATCH_MESHES)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE "RTRI_TEST_DATA_MESHES=\"${RTRI_DATA_MESHES}\""
                                               "RTRI_TEST_MESH_DIR=\"${RTRI_MESH_DIR}\"")
  endif()
  rtri_gated_test(${name} "${RTRI_BATCH_GATE}")
endfunction()

foreach(p f d)
  if(RTRI_BATCH_HAS_FP_CONTRACT)
    rtri_batch_test(test_batch_${p} ${p} OFF -ffp-contract=off)
  else()
    rtri_batch_test(test_batch_${p} ${p} OFF)
  endif()
  if(RTRI_BATCH_HAS_NATIVE AND RTRI_BATCH_HAS_FP_CONTRACT)
    if(RTRI_NATIVE_FLAGS)
      rtri_batch_test(test_batch_native_${p} ${p} OFF ${RTRI_NATIVE_FLAGS} -ffp-contract=off)
    endif()
    rtri_batch_test(test_batch_nosimd_${p} ${p} ON ${RTRI_NATIVE_FLAGS} -ffp-contract=off)
    rtri_batch_test(test_batch_fma_${p} ${p} OFF ${RTRI_NATIVE_FLAGS} -ffp-contract=fast)
    target_compile_definitions(test_batch_fma_${p} PRIVATE RTRI_TEST_CONTRACTED)
  else()
    message(STATUS "rtri batch tests: ${RTRI_NATIVE_FLAGS} or -ffp-contract not supported, native/fma variants skipped")
  endif()
  # clang's default contraction (-ffp-contract=on, fusing within an
  # expression): rtri.h's STDC FP_CONTRACT pragma keeps its own code unfused,
  # so every path must equal the scalar loop bit for bit.  With clang as the
  # compiler, a normal target; otherwise with a clang found beside it.
  if(RTRI_BATCH_HAS_NATIVE AND NOT CMAKE_CROSSCOMPILING)
    rtri_batch_expected_path(cpath OFF ${RTRI_NATIVE_FLAGS})
    if(CMAKE_C_COMPILER_ID MATCHES "Clang")
      rtri_batch_test(test_batch_clang_${p} ${p} OFF ${RTRI_NATIVE_FLAGS})
    else()
      find_program(RTRI_BATCH_CLANG NAMES clang clang-14 clang-15 clang-16)
      if(RTRI_BATCH_CLANG)
        set(cargs -std=c99 -O2 ${RTRI_NATIVE_FLAGS} -DRTRI_TEST_PRECISION_${p}
                  "-DRTRI_TEST_EXPECT_PATH=\"${cpath}\"" -I${PROJECT_SOURCE_DIR}/include
                  -I${CMAKE_CURRENT_SOURCE_DIR}/..)
        if(RTRI_BATCH_MESHES)
          list(APPEND cargs -I${PROJECT_SOURCE_DIR} "-DRTRI_TEST_MESH_DIR=\"${RTRI_BATCH_MESH_DIR}\"")
        endif()
        string(REPLACE ";" "|" cargs "${cargs}")
        add_test(NAME test_batch_clang_${p}
                 COMMAND ${CMAKE_COMMAND} -DCC=${RTRI_BATCH_CLANG} "-DARGS=${cargs}"
                         -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/test_batch.c
                         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/test_batch_clang_${p}
                         -P ${CMAKE_CURRENT_SOURCE_DIR}/other_cc.cmake)
      endif()
    endif()
  endif()
  # each x86 SIMD path whatever -march=native picks (tests/CMakeLists.txt:
  # skipped where the CPU lacks it)
  if(RTRI_ISA_TESTS AND RTRI_BATCH_HAS_FP_CONTRACT)
    if(RTRI_HAS_AVX2_FLAGS)
      set(RTRI_BATCH_GATE avx2)
      rtri_batch_test(test_batch_avx2_${p} ${p} OFF ${RTRI_AVX2_FLAGS} -ffp-contract=off)
    endif()
    if(RTRI_HAS_AVX512_FLAGS)
      set(RTRI_BATCH_GATE avx512vl)
      rtri_batch_test(test_batch_avx512_${p} ${p} OFF ${RTRI_AVX512_FLAGS} -ffp-contract=off)
      # the watertight batch under contraction (FMA on 512-bit lanes): bitwise equal, leak-free
      rtri_batch_test(test_batch_avx512_fma_${p} ${p} OFF ${RTRI_AVX512_FLAGS} -mfma -ffp-contract=fast)
      target_compile_definitions(test_batch_avx512_fma_${p} PRIVATE RTRI_TEST_CONTRACTED)
    endif()
    unset(RTRI_BATCH_GATE)
  endif()
  # RTRI_LONG_TESTS: 20 times the rays, on the best path for this machine
  if(RTRI_LONG_TESTS AND RTRI_BATCH_HAS_NATIVE AND RTRI_BATCH_HAS_FP_CONTRACT)
    rtri_batch_test(test_batch_long_${p} ${p} OFF ${RTRI_NATIVE_FLAGS} -ffp-contract=off)
    target_compile_definitions(test_batch_long_${p} PRIVATE RTRI_TEST_SCALE=20)
  endif()
endforeach()
