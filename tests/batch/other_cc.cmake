# Builds tests/batch/test_batch.c with another compiler and runs it (CTest:
# test_batch_clang_*): cmake -DCC=... -DSRC=... -DOUT=... -DARGS=a|b|c -P other_cc.cmake
# ARGS: the compile arguments, '|'-separated.  Fails on a compile error or a
# failing run.
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND ${CC} ${args} ${SRC} -o ${OUT} -lm
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "compile failed (${CC} ${args}):\n${out}")
endif()
execute_process(COMMAND ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${OUT} failed (exit ${rc})")
endif()
