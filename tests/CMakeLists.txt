# Unit tests of the core routines.  Every test program is built from one
# source twice: once for float (_f) and once for double (_d).
function(rtri_add_test name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rtri::rtri rtri_dev_flags)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

include(CheckCCompilerFlag)
check_c_compiler_flag("-march=native -ffp-contract=fast" RTRI_HAS_NATIVE_CONTRACT)
foreach(p f d)
  rtri_add_test(test_core_${p} test_core.c)
  target_compile_definitions(test_core_${p} PRIVATE RTRI_TEST_PRECISION_${p})
  # the same tests with the host's FMA and gcc's contraction of a*b+c into it
  if(RTRI_HAS_NATIVE_CONTRACT)
    rtri_add_test(test_core_fma_${p} test_core.c)
    target_compile_definitions(test_core_fma_${p} PRIVATE RTRI_TEST_PRECISION_${p})
    target_compile_options(test_core_fma_${p} PRIVATE -march=native -ffp-contract=fast)
  endif()
endforeach()

# Further suites (accuracy, fuzz, batch, ...) live in their own folders.
foreach(sub accuracy fuzz batch loaders)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()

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
set(_rtri_compilers "")
foreach(c gcc clang)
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
           -DGLM_OK=${_glm_ok} -P ${CMAKE_CURRENT_SOURCE_DIR}/compile/compile_check.cmake)
endif()

# The three ways to consume rtri: copy the header, add_subdirectory, find_package.
add_test(NAME consume COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}
         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/consume -DCC=${CMAKE_C_COMPILER}
         "-DGEN=${CMAKE_GENERATOR}" -P ${CMAKE_CURRENT_SOURCE_DIR}/consume/consume.cmake)
set_tests_properties(consume PROPERTIES ENVIRONMENT "CFLAGS=;LDFLAGS=")
