# structure/model: the mass-spring-damper parachute model (paper eqs (3)-(6)),
# its integrators (CVODE, and ARKODE's fixed-step DIRK) and the `structure`
# executable.
find_package(SUNDIALS REQUIRED COMPONENTS arkode)
add_library(cosim_structure_model
  src/parameters.cpp
  src/bulge_angle.cpp
  src/cala_loads.cpp
  src/meridional_springs.cpp
  src/initial_shape.cpp
  src/msd_model.cpp
  src/ode_integrator.cpp
  src/band_jacobian.cpp
  src/guarded_rhs.cpp
  src/cvode_integrator.cpp
  src/fixed_step_integrator.cpp)
target_include_directories(cosim_structure_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cosim_structure_model
  PUBLIC cosim_common
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunlinsoldense_shared SUNDIALS::sunlinsolband_shared
          SUNDIALS::sunmatrixdense_shared SUNDIALS::sunmatrixband_shared)

if(COSIM_BUILD_TESTS)
  add_executable(structure_model_tests
    tests/test_meridional_springs.cpp
    tests/test_bulge_angle.cpp
    tests/test_cala_loads.cpp
    tests/test_initial_shape.cpp
    tests/test_statics_and_energy.cpp
    tests/test_free_fall.cpp
    tests/test_tolerance_convergence.cpp
    tests/test_parameters.cpp
    tests/test_added_mass.cpp
    tests/test_warm_start.cpp
    tests/test_cvode_integrator.cpp
    tests/test_fixed_step_integrator.cpp
    tests/test_pressure_ramp.cpp)
  target_link_libraries(structure_model_tests PRIVATE cosim_structure_model GTest::gtest_main)
  gtest_discover_tests(structure_model_tests DISCOVERY_TIMEOUT 60)
endif()

# The participant (the model as the coupling engine's StructureAdapter) needs the
# coupler's adapter interface; the executable adds main().
add_library(cosim_structure_participant src/msd_adapter.cpp)
target_link_libraries(cosim_structure_participant PUBLIC cosim_structure_model cosim_coupler)
add_executable(structure ${PROJECT_SOURCE_DIR}/structure/main.cpp)
target_link_libraries(structure PRIVATE cosim_structure_participant)
if(COSIM_BUILD_TESTS)
  add_executable(structure_participant_tests tests/test_msd_adapter.cpp)
  target_link_libraries(structure_participant_tests PRIVATE cosim_structure_participant GTest::gtest_main)
  gtest_discover_tests(structure_participant_tests DISCOVERY_TIMEOUT 60)
endif()
