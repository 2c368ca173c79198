# fluid/physics/: what every fluid of the project shares, below both solvers:
# the turbulence closure (Spalart–Allmaras) and the distance to the sheet.
# It includes neither fluid/grid nor fluid/flow (docs/fluid.md, "Turbulence").
add_library(cosim_fluid_physics
  src/spalart_allmaras.cpp
  src/sheet_distance.cpp)
target_include_directories(cosim_fluid_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(COSIM_BUILD_TESTS)
  add_executable(fluid_physics_tests
    tests/test_spalart_allmaras.cpp
    tests/test_sheet_distance.cpp)
  target_link_libraries(fluid_physics_tests PRIVATE cosim_fluid_physics GTest::gtest_main)
  gtest_discover_tests(fluid_physics_tests DISCOVERY_TIMEOUT 60)
endif()
