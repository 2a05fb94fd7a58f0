# Unit tests of the core routines.  Every test program is built from one
# source twice: once for float (_f) and once for double (_d).
function(rtri_add_test name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rtri::rtri rtri_dev_flags)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

include(CheckCCompilerFlag)
include(CheckCSourceCompiles)
# The flags of the builds for "this machine" (the FMA, native and batch path
# variants): -march=native; when cross-compiling (native would describe the
# build host, and aarch64 gcc has no -march=native) RTRI_TARGET_FLAGS,
# empty by default: the target's baseline, which for aarch64 has NEON and FMA.
set(RTRI_TARGET_FLAGS "" CACHE STRING "flags of the native test variants when cross-compiling")
if(CMAKE_CROSSCOMPILING)
  separate_arguments(RTRI_NATIVE_FLAGS UNIX_COMMAND "${RTRI_TARGET_FLAGS}")
else()
  set(RTRI_NATIVE_FLAGS -march=native)
endif()
string(REPLACE ";" " " _rtri_native "${RTRI_NATIVE_FLAGS}")
check_c_compiler_flag("${_rtri_native} -ffp-contract=fast" RTRI_HAS_NATIVE_CONTRACT)
# Does the default build already fuse a*b+c (gcc in GNU mode on a target
# whose baseline has FMA: aarch64)?  Then test without contraction as well.
check_c_source_compiles("#ifndef __FP_FAST_FMA\n#error no fused multiply-add\n#endif\nint main(void) { return 0; }"
                        RTRI_DEFAULT_HAS_FMA)
check_c_compiler_flag(-ffp-contract=off RTRI_HAS_FP_CONTRACT_OFF)
foreach(p f d)
  rtri_add_test(test_core_${p} test_core.c)
  target_compile_definitions(test_core_${p} PRIVATE RTRI_TEST_PRECISION_${p})
  # the same tests with the host's FMA and gcc's contraction of a*b+c into it
  if(RTRI_HAS_NATIVE_CONTRACT)
    rtri_add_test(test_core_fma_${p} test_core.c)
    target_compile_definitions(test_core_fma_${p} PRIVATE RTRI_TEST_PRECISION_${p})
    target_compile_options(test_core_fma_${p} PRIVATE ${RTRI_NATIVE_FLAGS} -ffp-contract=fast)
  endif()
  if(RTRI_DEFAULT_HAS_FMA AND RTRI_HAS_FP_CONTRACT_OFF)
    rtri_add_test(test_core_nofma_${p} test_core.c)
    target_compile_definitions(test_core_nofma_${p} PRIVATE RTRI_TEST_PRECISION_${p})
    target_compile_options(test_core_nofma_${p} PRIVATE -ffp-contract=off)
  endif()
endforeach()

# Builds for instruction sets this CPU may lack (the batch's and the BVH's
# AVX2 and AVX-512 paths, whatever -march=native picks): compiled whenever
# the compiler has the flags, run through cpu_gate, which exits 77 (CTest:
# skipped, never passed) where the CPU lacks them.  x86 hosts only, not when
# cross-compiling (the gate reads the CPU it runs on).
set(RTRI_ISA_TESTS OFF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND NOT CMAKE_CROSSCOMPILING AND CMAKE_HOST_UNIX
   AND CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  set(RTRI_ISA_TESTS ON)
  add_executable(cpu_gate cpu_gate.c)
  set(RTRI_AVX2_FLAGS -mavx2 -mfma)
  set(RTRI_AVX512_FLAGS -mavx512f -mavx512vl) # the batch needs F; the BVH's float node and leaves use VL
  check_c_compiler_flag("-mavx2 -mfma" RTRI_HAS_AVX2_FLAGS)
  check_c_compiler_flag("-mavx512f -mavx512vl" RTRI_HAS_AVX512_FLAGS)
endif()
# rtri_gated_test(<name> <avx2|avx512f|avx512vl|"">): add_test for target <name>
# behind cpu_gate (exit 77: skipped), or plainly when the feature is empty
function(rtri_gated_test name feature)
  if(feature)
    add_test(NAME ${name} COMMAND cpu_gate ${feature} $<TARGET_FILE:${name}>)
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
endfunction()

# Further suites (accuracy, fuzz, batch, loaders, consume) live in their own folders.
foreach(sub accuracy fuzz batch loaders consume bvh scale)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/exact/CMakeLists.txt) # issue 11
  add_subdirectory(exact)
endif()

# The GLM overloads, against the C routines.
if(glm_FOUND)
  add_executable(test_glm test_glm.cpp)
  target_link_libraries(test_glm PRIVATE rtri::rtri rtri_dev_flags glm::glm)
  add_test(NAME test_glm COMMAND test_glm)
else()
  message(STATUS "rtri: GLM not found (Debian: libglm-dev); the GLM overload test is skipped")
endif()

# The header alone and from two linked translation units, as C99 and C++11,
# with gcc and clang (whichever are installed), under strict -Werror.
# Cross-compiling: the cross gcc (and clang --target=RTRI_CLANG_TARGET when
# the toolchain file names one), the programs run under the emulator.
set(_rtri_compilers "")
set(_rtri_cc_cross "")
if(CMAKE_CROSSCOMPILING)
  if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
    list(APPEND _rtri_compilers ${CMAKE_C_COMPILER})
  endif()
  set(_rtri_cc_try clang)
  if(NOT RTRI_CLANG_TARGET)
    set(_rtri_cc_try "")
    message(STATUS "rtri: cross-compiling without RTRI_CLANG_TARGET: the compile check skips clang")
  endif()
  string(REPLACE ";" "|" _rtri_emu "${CMAKE_CROSSCOMPILING_EMULATOR}")
  string(REPLACE ";" "|" _rtri_nat "${RTRI_NATIVE_FLAGS}")
  separate_arguments(_rtri_base UNIX_COMMAND "${CMAKE_C_FLAGS}")
  string(REPLACE ";" "|" _rtri_base "${_rtri_base}")
  set(_rtri_cc_cross "-DEMULATOR=${_rtri_emu}" "-DNATIVE=${_rtri_nat}" "-DCLANG_FLAGS=--target=${RTRI_CLANG_TARGET}"
      "-DBASE_FLAGS=${_rtri_base}")
else()
  set(_rtri_cc_try gcc clang)
endif()
foreach(c ${_rtri_cc_try})
  find_program(RTRI_${c}_PROGRAM ${c})
  if(RTRI_${c}_PROGRAM)
    list(APPEND _rtri_compilers ${RTRI_${c}_PROGRAM})
  else()
    message(STATUS "rtri: ${c} not found; the compile check skips it")
  endif()
endforeach()
if(_rtri_compilers)
  set(_glm_ok 0)
  if(glm_FOUND)
    set(_glm_ok 1)
  endif()
  string(REPLACE ";" "," _rtri_compilers_arg "${_rtri_compilers}")
  add_test(NAME compile_check COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/compile_check "-DCOMPILERS=${_rtri_compilers_arg}"
           -DGLM_OK=${_glm_ok} ${_rtri_cc_cross}
           "-DEXE_SUFFIX=${CMAKE_EXECUTABLE_SUFFIX}" "-DLINK_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/compile/compile_check.cmake)
endif()

# gdb, gcov and ctags see the header's function bodies line by line
# (tests/compile/tools_check.sh; skipped where the tool is missing).
if(NOT CMAKE_CROSSCOMPILING AND CMAKE_C_COMPILER_ID STREQUAL "GNU")
  foreach(tool gdb gcov ctags)
    add_test(NAME header_${tool} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/compile/tools_check.sh ${tool}
             ${CMAKE_C_COMPILER} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/header_${tool})
    set_tests_properties(header_${tool} PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "CFLAGS=;LDFLAGS=")
  endforeach()
endif()
