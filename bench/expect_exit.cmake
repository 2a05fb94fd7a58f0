# cmake -DCMD=program -DARGS=a|b -DRC=code -DMATCH=text -P expect_exit.cmake
# passes when the program exits with RC and its output contains MATCH
string(REPLACE "|" ";" ARGS "${ARGS}")
execute_process(COMMAND ${CMD} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc STREQUAL "${RC}")
  message(FATAL_ERROR "expected exit status ${RC}, got ${rc}")
endif()
string(FIND "${out}${err}" "${MATCH}" pos)
if(pos EQUAL -1)
  message(FATAL_ERROR "output lacks \"${MATCH}\"")
endif()
