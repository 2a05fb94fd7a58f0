# The ways to consume rtri (tests/consume/consume.cmake), one CTest test each.
# Host builds only: the consumers are built and run with the host's tools.
if(CMAKE_CROSSCOMPILING)
  message(STATUS "rtri: cross-compiling: the consume tests (host packaging) are skipped")
  return()
endif()
foreach(_mode copy subdir subdir_cxx fetch_cxx find pkgconfig)
  add_test(NAME consume_${_mode}
           COMMAND ${CMAKE_COMMAND} -DMODE=${_mode} -DSRC=${PROJECT_SOURCE_DIR}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${_mode} -DCC=${CMAKE_C_COMPILER}
                   -DCXX=${CMAKE_CXX_COMPILER} "-DGEN=${CMAKE_GENERATOR}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consume.cmake)
  # the consumers see neither our flags nor our sanitizers
  set_tests_properties(consume_${_mode} PROPERTIES ENVIRONMENT "CFLAGS=;CXXFLAGS=;LDFLAGS="
                       SKIP_REGULAR_EXPRESSION "SKIPPED: " LABELS consume)
endforeach()
