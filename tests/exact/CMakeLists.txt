# Exact predicates, point in mesh and mesh check (issue 11):
# now in include/rtri.h.  test_rule needs nothing; test_predicates and
# test_inside need GMP (Debian: libgmp-dev) for their exact references.
# RTRI_LONG_TESTS runs 20x more cases.  test_inside checks data/meshes/spot.obj
# and fandisk.obj from RTRI_MESH_DIR when present.

if(RTRI_LONG_TESTS)
  set(_rtri_exact_scale 100)
  set(_rtri_inside_scale 20)
else()
  set(_rtri_exact_scale 2)
  set(_rtri_inside_scale 1)
endif()

function(rtri_exact_target name src strict)
  add_executable(${name} ${src})
  # rtri.h as a system header: the strict warnings below are the draft's
  target_include_directories(${name} SYSTEM PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(${name} PRIVATE rtri_dev_flags)
  if(RTRI_LIBM)
    target_link_libraries(${name} PRIVATE m)
  endif()
  if(strict AND CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${name} PRIVATE -Wconversion -Wdouble-promotion)
  endif()
  set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
endfunction()

rtri_exact_target(test_exact_rule test_rule.c ON)
add_test(NAME exact_rule COMMAND test_exact_rule)

# the draft as C++11 under -Wold-style-cast
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_executable(test_exact_cpp test_cpp.cpp)
  target_include_directories(test_exact_cpp SYSTEM PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(test_exact_cpp PRIVATE rtri_dev_flags)
  target_compile_options(test_exact_cpp PRIVATE -Wconversion -Wdouble-promotion -Wold-style-cast)
  set_target_properties(test_exact_cpp PROPERTIES CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  add_test(NAME exact_cpp COMMAND test_exact_cpp)
endif()

find_path(RTRI_GMP_INCLUDE gmp.h)
find_library(RTRI_GMP_LIB gmp)
if(NOT (RTRI_GMP_INCLUDE AND RTRI_GMP_LIB))
  message(STATUS "rtri exact: GMP not found (Debian: libgmp-dev): the exact predicate and inside tests are skipped")
  return()
endif()

# the predicates with Dekker's split (the default x86-64 target has no FMA)
# and, where the host has one, with fma and gcc's contraction
set(_rtri_exact_variants plain)
if(RTRI_HAS_NATIVE_CONTRACT)
  list(APPEND _rtri_exact_variants native)
endif()
foreach(v ${_rtri_exact_variants})
  rtri_exact_target(test_exact_predicates_${v} test_predicates.c ON)
  target_include_directories(test_exact_predicates_${v} PRIVATE ${RTRI_GMP_INCLUDE})
  target_link_libraries(test_exact_predicates_${v} PRIVATE ${RTRI_GMP_LIB})
  # (tools/mesh.h is not -Wconversion clean: no strict flags here)
  rtri_exact_target(test_exact_inside_${v} test_inside.c OFF)
  target_include_directories(test_exact_inside_${v} PRIVATE ${RTRI_GMP_INCLUDE})
  target_link_libraries(test_exact_inside_${v} PRIVATE ${RTRI_GMP_LIB})
  if(v STREQUAL "native")
    target_compile_options(test_exact_predicates_${v} PRIVATE ${RTRI_NATIVE_FLAGS} -ffp-contract=fast)
    target_compile_options(test_exact_inside_${v} PRIVATE ${RTRI_NATIVE_FLAGS} -ffp-contract=fast)
  endif()
  add_test(NAME exact_predicates_${v} COMMAND test_exact_predicates_${v} ${_rtri_exact_scale})
  set(_rtri_extra -)
  if(RTRI_MESH_DIR AND EXISTS ${RTRI_MESH_DIR}/fandisk.obj)
    set(_rtri_extra ${RTRI_MESH_DIR})
  endif()
  add_test(NAME exact_inside_${v} COMMAND test_exact_inside_${v} ${RTRI_DATA_MESHES} ${_rtri_extra} ${_rtri_inside_scale})
endforeach()
