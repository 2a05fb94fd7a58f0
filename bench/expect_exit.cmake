# cmake -DCMD=program -DARGS=a|b -DRC=code -DMATCH=text [-DEMU=emulator|args] [-DABSENT=file]
#       -P expect_exit.cmake
# passes when the program exits with RC, its output contains MATCH, and (when
# given) it has not created the file ABSENT
if(ABSENT)
  file(REMOVE ${ABSENT})
endif()
string(REPLACE "|" ";" ARGS "${ARGS}")
string(REPLACE "|" ";" EMU "${EMU}")
execute_process(COMMAND ${EMU} ${CMD} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc STREQUAL "${RC}")
  message(FATAL_ERROR "expected exit status ${RC}, got ${rc}")
endif()
string(FIND "${out}${err}" "${MATCH}" pos)
if(pos EQUAL -1)
  message(FATAL_ERROR "output lacks \"${MATCH}\"")
endif()
if(ABSENT AND EXISTS ${ABSENT})
  message(FATAL_ERROR "${ABSENT} was written")
endif()
