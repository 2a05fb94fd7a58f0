# Unit tests of the core routines.  Every test program is built from one
# source twice: once for float (_f) and once for double (_d).
function(rtri_add_test name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rtri::rtri rtri_dev_flags)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

foreach(p f d)
  rtri_add_test(test_core_${p} test_core.c)
  target_compile_definitions(test_core_${p} PRIVATE RTRI_TEST_PRECISION_${p})
endforeach()

# Further suites (accuracy, fuzz, batch, ...) live in their own folders.
foreach(sub accuracy fuzz batch loaders)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
