# common/: what every participant shares: case-file loading and validation,
# the air (the "air" section, the standard atmosphere), the HDF5 recorder,
# run settings, logging, canopy-shape geometry and the interface mapping
# (Lagrange interpolation along arc length, used by the grid, the fluid and a stub),
# the thread count of the compute kernels (OpenMP), the programs' command lines (CLI11),
# and the tridiagonal line solves of the grid and the fluid (header-only).
add_library(cosim_common
  src/config.cpp
  src/key_spellings.cpp
  src/air.cpp
  src/air_settings.cpp
  src/standard_atmosphere.cpp
  src/recorder.cpp
  src/run_settings.cpp
  src/log.cpp
  src/geometry.cpp
  src/shape_sequence.cpp
  src/mapping.cpp
  src/interrupt.cpp
  src/state_archive.cpp
  src/threads.cpp
  src/command_line.cpp)
target_include_directories(cosim_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cosim_common PUBLIC nlohmann_json::nlohmann_json hdf5::hdf5 Eigen3::Eigen CLI11::CLI11
                                    PRIVATE OpenMP::OpenMP_CXX)

if(COSIM_BUILD_TESTS)
  add_executable(common_tests tests/test_config.cpp tests/test_recorder.cpp tests/test_geometry.cpp
    tests/test_standard_atmosphere.cpp tests/test_air_settings.cpp tests/test_mapping.cpp tests/test_state_archive.cpp
    tests/test_tridiagonal.cpp tests/test_reduction.cpp tests/test_state_fields.cpp)
  target_link_libraries(common_tests PRIVATE cosim_common GTest::gtest_main)
  gtest_discover_tests(common_tests)
endif()
