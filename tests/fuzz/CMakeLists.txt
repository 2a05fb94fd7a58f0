# Fuzzing (issue 3).  fuzz_replay runs the seed corpus (and saved crash
# inputs) through the fuzz target in every build, with no fuzzing time; the
# libFuzzer binary itself needs clang: target rtri_fuzz when the C compiler
# is clang, otherwise use `tests/fuzz/run_fuzz.sh rtri` (builds it with clang).
file(GLOB RTRI_FUZZ_CORPUS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/*)
add_executable(fuzz_replay fuzz_rtri.c)
target_compile_definitions(fuzz_replay PRIVATE RTRI_FUZZ_REPLAY)
target_link_libraries(fuzz_replay PRIVATE rtri::rtri rtri_dev_flags)
# The batch checks demand the scalar loop's bits; gcc's default contraction
# on FMA targets (every aarch64) may fuse the two differently (rtri.h BATCH).
include(CheckCCompilerFlag)
check_c_compiler_flag(-ffp-contract=off RTRI_FUZZ_HAS_FP_CONTRACT)
if(RTRI_FUZZ_HAS_FP_CONTRACT)
  target_compile_options(fuzz_replay PRIVATE -ffp-contract=off)
endif()
add_test(NAME fuzz_replay COMMAND fuzz_replay ${RTRI_FUZZ_CORPUS})

if(CMAKE_C_COMPILER_ID MATCHES "Clang")
  add_executable(rtri_fuzz EXCLUDE_FROM_ALL fuzz_rtri.c)
  target_link_libraries(rtri_fuzz PRIVATE rtri::rtri)
  target_compile_options(rtri_fuzz PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(rtri_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
else()
  message(STATUS "rtri fuzz: C compiler is not clang: build the libFuzzer target with tests/fuzz/run_fuzz.sh rtri")
endif()
