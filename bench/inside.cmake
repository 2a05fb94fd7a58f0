# issue 11: rtri_inside_bench (bench/inside_bench.cpp), rtri_bvh_inside_* beside
# CGAL's Side_of_triangle_mesh (Debian libcgal-dev, header-only, with GMP and
# MPFR) when found, and the brute-force loop.  Its own program for now (C++
# for CGAL); the smoke test checks 0 errors on a few queries, no timing.
find_package(CGAL QUIET)
add_executable(rtri_inside_bench ${CMAKE_CURRENT_LIST_DIR}/inside_bench.cpp)
target_link_libraries(rtri_inside_bench PRIVATE rtri::rtri rtri_dev_flags)
set_target_properties(rtri_inside_bench PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON)
target_compile_options(rtri_inside_bench PRIVATE -O2)
if(CGAL_FOUND)
  message(STATUS "rtri: CGAL ${CGAL_VERSION} for rtri_inside_bench")
  target_link_libraries(rtri_inside_bench PRIVATE CGAL::CGAL)
  target_compile_definitions(rtri_inside_bench PRIVATE RTRI_HAVE_CGAL)
else()
  message(STATUS "rtri: no CGAL (Debian: libcgal-dev): rtri_inside_bench runs without it")
endif()
if(RTRI_BUILD_TESTS)
  set(_ri_extra "")
  if(RTRI_MESH_DIR AND EXISTS ${RTRI_MESH_DIR}/fandisk.obj)
    set(_ri_extra --extra ${RTRI_MESH_DIR})
  endif()
  add_test(NAME inside_bench_smoke
           COMMAND rtri_inside_bench --queries 200 --reps 1 --data ${RTRI_DATA_MESHES} ${_ri_extra})
endif()
