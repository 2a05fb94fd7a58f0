# Accuracy and numerical-stability suite (issue 3).  Optional pieces are
# detected and skipped with a message: GMP + MPFR (exact answers computed
# live; without them the checked-in vectors.txt is used), GLM, cglm, Embree
# 3 or 4 (peers in the table).  Leak test meshes: generated ones and
# data/meshes/spot.obj always, fandisk and the bunny from RTRI_MESH_DIR.

find_path(RTRI_GMP_INCLUDE gmp.h)
find_library(RTRI_GMP_LIB gmp)
find_path(RTRI_MPFR_INCLUDE mpfr.h)
find_library(RTRI_MPFR_LIB mpfr)
if(RTRI_GMP_INCLUDE AND RTRI_GMP_LIB AND RTRI_MPFR_INCLUDE AND RTRI_MPFR_LIB)
  set(RTRI_ACC_GMP ON)
else()
  set(RTRI_ACC_GMP OFF)
  message(STATUS "rtri accuracy: GMP/MPFR not found: exact answers come from tests/accuracy/vectors.txt")
endif()

find_path(RTRI_CGLM_INCLUDE cglm/cglm.h)
if(NOT glm_FOUND)
  message(STATUS "rtri accuracy: GLM not found: no GLM column")
endif()
if(NOT RTRI_CGLM_INCLUDE)
  message(STATUS "rtri accuracy: cglm not found: no cglm column")
endif()
if(NOT RTRI_EMBREE_FOUND)
  message(STATUS "rtri accuracy: no Embree (${RTRI_EMBREE_WHY}): no Embree column")
endif()

if(RTRI_LONG_TESTS)
  set(RTRI_ACC_CASES 500000)
else()
  set(RTRI_ACC_CASES 5000)
endif()

# the peers, as one static library the accuracy and leak programs share
add_library(rtri_acc_peers STATIC peers_none.c)
target_include_directories(rtri_acc_peers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(rtri_acc_peers PUBLIC rtri::rtri rtri_dev_flags)
if(glm_FOUND)
  target_sources(rtri_acc_peers PRIVATE peer_glm.cpp)
  target_compile_definitions(rtri_acc_peers PUBLIC RTRI_ACC_HAVE_GLM)
  target_link_libraries(rtri_acc_peers PRIVATE glm::glm)
endif()
if(RTRI_CGLM_INCLUDE)
  target_sources(rtri_acc_peers PRIVATE peer_cglm.c)
  target_compile_definitions(rtri_acc_peers PUBLIC RTRI_ACC_HAVE_CGLM)
  target_include_directories(rtri_acc_peers PRIVATE ${RTRI_CGLM_INCLUDE})
endif()
if(RTRI_EMBREE_FOUND) # Embree 3 or 4: cmake/rtri_embree.cmake
  target_sources(rtri_acc_peers PRIVATE peer_embree.c)
  target_compile_definitions(rtri_acc_peers PUBLIC RTRI_ACC_HAVE_EMBREE)
  target_link_libraries(rtri_acc_peers PUBLIC rtri_embree)
endif()

add_executable(rtri_accuracy rtri_accuracy.c)
target_link_libraries(rtri_accuracy PRIVATE rtri_acc_peers)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _rtri_acc_bt)
target_compile_definitions(rtri_accuracy PRIVATE
  "RTRI_ACC_BUILD=\"${CMAKE_BUILD_TYPE} ${CMAKE_C_FLAGS} ${CMAKE_C_FLAGS_${_rtri_acc_bt}}\"")
if(RTRI_ACC_GMP)
  target_compile_definitions(rtri_accuracy PRIVATE RTRI_ACC_HAVE_GMP)
  target_include_directories(rtri_accuracy PRIVATE ${RTRI_GMP_INCLUDE} ${RTRI_MPFR_INCLUDE})
  target_link_libraries(rtri_accuracy PRIVATE ${RTRI_MPFR_LIB} ${RTRI_GMP_LIB})
  add_test(NAME accuracy_exact COMMAND rtri_accuracy --cases ${RTRI_ACC_CASES})
endif()
# always: the checked-in exact vectors (the only exact source without GMP)
add_test(NAME accuracy_vectors COMMAND rtri_accuracy --vectors ${CMAKE_CURRENT_SOURCE_DIR}/vectors.txt)
if(RTRI_ACC_GMP)
  add_test(NAME accuracy_vectors_verify COMMAND rtri_accuracy --vectors ${CMAKE_CURRENT_SOURCE_DIR}/vectors.txt --verify --no-peers)
  # the tool that writes vectors.txt
  add_executable(rtri_gen_vectors ${PROJECT_SOURCE_DIR}/tools/gen_vectors.c)
  target_include_directories(rtri_gen_vectors PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${RTRI_GMP_INCLUDE} ${RTRI_MPFR_INCLUDE})
  target_link_libraries(rtri_gen_vectors PRIVATE rtri_dev_flags ${RTRI_MPFR_LIB} ${RTRI_GMP_LIB})
  if(RTRI_LIBM)
    target_link_libraries(rtri_gen_vectors PRIVATE m)
  endif()
endif()

# watertightness: generated meshes and spot.obj (data/meshes) always; the
# extras of RTRI_MESH_DIR when it has them (each adds rows, none is needed)
target_compile_definitions(rtri_accuracy PRIVATE RTRI_ACC_HAVE_MESH_H)
target_include_directories(rtri_accuracy PRIVATE ${PROJECT_SOURCE_DIR}/tools)
set(_rtri_acc_meshes --mesh ${RTRI_DATA_MESHES}/spot.obj)
foreach(_m fandisk.obj stanford-bunny.obj)
  if(RTRI_MESH_DIR AND EXISTS ${RTRI_MESH_DIR}/${_m})
    list(APPEND _rtri_acc_meshes --mesh ${RTRI_MESH_DIR}/${_m})
  endif()
endforeach()
add_test(NAME accuracy_leaks COMMAND rtri_accuracy --no-families --leaks ${_rtri_acc_meshes})

if(RTRI_EMBREE_FOUND)
  # rtri_accuracy loads Embree in every test: ctest -L embree (CI's Embree 4 build)
  get_directory_property(_rtri_acc_tests TESTS)
  set_tests_properties(${_rtri_acc_tests} PROPERTIES LABELS embree)
endif()

# docs/accuracy.md, the table the README links: cmake --build <dir> --target accuracy_doc
# Its meshes are the ones every clone has (generated, and data/meshes/spot.obj),
# so anyone can regenerate it; rtri_accuracy refuses to write it when one of
# them cannot be loaded, and a build without GMP has no exact families to write.
if(RTRI_ACC_GMP)
  add_custom_target(accuracy_doc
    COMMAND rtri_accuracy --cases 20000 --leaks --mesh data/meshes/spot.obj --markdown docs/accuracy.md
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DEPENDS rtri_accuracy
    COMMENT "writing docs/accuracy.md"
    VERBATIM)
else()
  add_custom_target(accuracy_doc
    COMMAND ${CMAKE_COMMAND} -E echo "accuracy_doc: needs GMP and MPFR (Debian: libgmp-dev libmpfr-dev); docs/accuracy.md not written"
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
endif()

# the refusal itself: a mesh that cannot be loaded means no table is written
string(REPLACE ";" "|" _rtri_acc_emu "${CMAKE_CROSSCOMPILING_EMULATOR}")
add_test(NAME accuracy_doc_refuses_missing_mesh
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:rtri_accuracy>
                 -DARGS=--no-families|--leaks|--mesh|${CMAKE_CURRENT_BINARY_DIR}/no-such-mesh.obj|--markdown|${CMAKE_CURRENT_BINARY_DIR}/refused.md
                 -DRC=2 "-DMATCH=NOT writing ${CMAKE_CURRENT_BINARY_DIR}/refused.md"
                 -DABSENT=${CMAKE_CURRENT_BINARY_DIR}/refused.md "-DEMU=${_rtri_acc_emu}"
                 -P ${PROJECT_SOURCE_DIR}/bench/expect_exit.cmake)
