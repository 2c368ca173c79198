# fluid/grid/: the elliptic C-grid around the canopy: surface curve,
# boundaries, clustering, elliptic solver, per-step update, grid velocity and
# swept volumes, quality; its unit tests.
add_library(cosim_grid
  src/grid_settings.cpp
  src/clustering.cpp
  src/surface_curve.cpp
  src/boundary.cpp
  src/elliptic_solver.cpp
  src/coarse_correction.cpp
  src/c_grid.cpp
  src/grid_update.cpp
  src/quality.cpp
  src/grid_file.cpp
  src/grid_archive.cpp)
target_include_directories(cosim_grid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cosim_grid PUBLIC cosim_common PRIVATE hdf5::hdf5 lapacke::lapacke OpenMP::OpenMP_CXX)
target_compile_definitions(cosim_grid PRIVATE EIGEN_DONT_PARALLELIZE)  # the threads are fluid.threads

if(COSIM_BUILD_TESTS)
  add_executable(grid_tests
    tests/test_clustering.cpp
    tests/test_surface_curve.cpp
    tests/test_sphere_grid.cpp
    tests/test_canopy_grid.cpp
    tests/test_settings.cpp
    tests/test_grid_file.cpp
    tests/test_band_lu.cpp)
  target_link_libraries(grid_tests PRIVATE cosim_grid GTest::gtest_main)
  gtest_discover_tests(grid_tests DISCOVERY_TIMEOUT 60)
endif()
