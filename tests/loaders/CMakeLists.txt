# Unit tests of the mesh loaders in tools/mesh.h.  The test writes its good
# and malformed files into a folder of the build tree, then loads the real
# meshes: data/meshes/spot.obj always, the others when RTRI_MESH_DIR has them.
add_executable(test_loaders test_loaders.c)
target_link_libraries(test_loaders PRIVATE rtri_dev_flags)
if(RTRI_LIBM)
  target_link_libraries(test_loaders PRIVATE m)
endif()
set_target_properties(test_loaders PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
set(_rtri_loader_tmp ${CMAKE_CURRENT_BINARY_DIR}/loader_files)
file(MAKE_DIRECTORY ${_rtri_loader_tmp})
add_test(NAME loaders COMMAND test_loaders ${_rtri_loader_tmp} ${RTRI_DATA_MESHES} ${RTRI_MESH_DIR})

# The generated meshes of tools/gen_mesh.h: closed, outward, genus, deterministic
# (with the 1.5 M triangle noisy sphere: under a second at -O2)
add_executable(test_gen_mesh test_gen_mesh.c)
target_link_libraries(test_gen_mesh PRIVATE rtri_dev_flags)
if(RTRI_LIBM)
  target_link_libraries(test_gen_mesh PRIVATE m)
endif()
set_target_properties(test_gen_mesh PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
add_test(NAME gen_mesh COMMAND test_gen_mesh --large)

# The libFuzzer target of the loaders (tests/loaders/fuzz_mesh.c, needs clang;
# see its header) replayed over the seed corpus and the saved regressions in
# every build, without fuzzing.
file(GLOB _rtri_loader_corpus CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/*)
add_executable(loaders_fuzz_replay fuzz_mesh.c)
target_compile_definitions(loaders_fuzz_replay PRIVATE RTRI_FUZZ_REPLAY)
target_link_libraries(loaders_fuzz_replay PRIVATE rtri_dev_flags)
if(RTRI_LIBM)
  target_link_libraries(loaders_fuzz_replay PRIVATE m)
endif()
set_target_properties(loaders_fuzz_replay PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
add_test(NAME loaders_fuzz_replay COMMAND loaders_fuzz_replay ${_rtri_loader_corpus})
