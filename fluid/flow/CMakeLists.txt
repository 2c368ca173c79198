# fluid/flow/: the ALE finite-volume Navier–Stokes solver, the `fluid`
# executable (with the C-grid of fluid/grid/).
add_library(cosim_flow
  src/geometry_metrics.cpp
  src/grid_motion.cpp
  src/boundary_conditions.cpp
  src/gradients.cpp
  src/momentum.cpp
  src/implicit_momentum.cpp
  src/time_scheme.cpp
  src/projection.cpp
  src/porous_wall.cpp
  src/multigrid.cpp
  src/pressure_solver.cpp
  src/nonorthogonal_pressure.cpp
  src/divergence_guard.cpp
  src/turbulence_transport.cpp
  src/ale_solver.cpp)
# StructuredGrid (a header-only struct) is the one type shared with the grid library.
target_include_directories(cosim_flow PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                             ${PROJECT_SOURCE_DIR}/fluid/grid/include)
target_link_libraries(cosim_flow PUBLIC cosim_common cosim_fluid_physics Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
# The kernels' threads are fluid.threads (cosim/common/threads.hpp); Eigen's own stay off.
target_compile_definitions(cosim_flow PRIVATE EIGEN_DONT_PARALLELIZE)

if(COSIM_BUILD_TESTS)
  add_executable(flow_tests
    tests/test_grid_motion.cpp
    tests/test_pressure_solver.cpp
    tests/test_multigrid.cpp
    tests/test_poiseuille.cpp
    tests/test_manufactured.cpp
    tests/test_implicit_momentum.cpp
    tests/test_stokes_plate.cpp
    tests/test_womersley.cpp
    tests/test_porous_wall.cpp
    tests/test_threads.cpp
    tests/test_viscosity.cpp
    tests/test_turbulence_transport.cpp)
  target_link_libraries(flow_tests PRIVATE cosim_flow cosim_grid GTest::gtest_main)
  gtest_discover_tests(flow_tests DISCOVERY_TIMEOUT 60)
endif()

# The participant needs the C-grid library (fluid/grid).
if(TARGET cosim_grid)
  add_library(cosim_fluid_participant
    src/fluid_settings.cpp
    src/polar_grid.cpp
    src/surface_loads.cpp
    src/field_output.cpp
    src/fluid_adapter.cpp)
  target_link_libraries(cosim_fluid_participant PUBLIC cosim_flow cosim_grid cosim_coupler)
  add_executable(fluid ${PROJECT_SOURCE_DIR}/fluid/main.cpp)
  target_link_libraries(fluid PRIVATE cosim_fluid_participant)
  if(COSIM_BUILD_TESTS)
    add_executable(fluid_participant_tests tests/test_surface_loads.cpp tests/test_checkpoint.cpp
                                           tests/test_settings.cpp tests/test_porous_cgrid.cpp
                                           tests/test_state_lists.cpp)
    target_link_libraries(fluid_participant_tests PRIVATE cosim_fluid_participant GTest::gtest_main)
    gtest_discover_tests(fluid_participant_tests DISCOVERY_TIMEOUT 60)
  endif()
endif()

# Validation cases (docs/validation.md): long runs through `cosim run`, labelled
# `validation` so that the default suite stays fast: ctest -L validation.
if(COSIM_BUILD_TESTS AND TARGET cosim_grid AND TARGET cosim)
  set(_cfg ${PROJECT_SOURCE_DIR}/configs/validation)
  function(cosim_fluid_validation name config sets wake_args)
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DWAKE=$<TARGET_FILE:sphere_wake>
                     -DCONFIG=${config} -DOUT=${CMAKE_BINARY_DIR}/validation/${name} "-DSETS=${sets}"
                     "-DWAKE_ARGS=${wake_args}" -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_validation.cmake)
    set_tests_properties(${name} PROPERTIES LABELS validation TIMEOUT 14400)
  endfunction()
  # Sphere grid study at Re = 100 (Johnson & Patel 1999: C_D 1.087, L_s 0.88 D);
  # the acceptance (2%, 5%) applies to the finest grid, the others report.
  # The three grids are geometrically similar, ratio 1.5 in both directions: the
  # first cell scales with the grid (q_coarse = q_medium^1.5, q_fine = q_medium^(2/3)
  # for the geometric stretching out to the same 25 m far field).
  set(_coarse "fluid.grid.cells_around=64;fluid.grid.cells_out=56;fluid.grid.first_cell_m=0.012193")
  set(_fine "fluid.grid.cells_around=144;fluid.grid.cells_out=126;fluid.grid.first_cell_m=0.0052774")
  cosim_fluid_validation(validation_sphere_re100_64x56 ${_cfg}/sphere_re100.json "${_coarse}" "1;1")
  cosim_fluid_validation(validation_sphere_re100_96x84 ${_cfg}/sphere_re100.json "" "1;1")
  cosim_fluid_validation(validation_sphere_re100_144x126 ${_cfg}/sphere_re100.json "${_fine}"
                         "1;1;--check-cd;1.087;0.02;--check-ls;0.88;0.05")
  # Re = 20, 50 on the same three grids: reported against the Clift-Grace-Weber
  # correlation and Johnson & Patel's wake length (no acceptance in the issue).
  foreach(_re 20 50)
    cosim_fluid_validation(validation_sphere_re${_re}_64x56 ${_cfg}/sphere_re${_re}.json "${_coarse}" "1;1")
    cosim_fluid_validation(validation_sphere_re${_re}_96x84 ${_cfg}/sphere_re${_re}.json "" "1;1")
    cosim_fluid_validation(validation_sphere_re${_re}_144x126 ${_cfg}/sphere_re${_re}.json "${_fine}" "1;1")
  endforeach()
  # Disk added mass: mean drag over 0.02-0.1 s within 10% of (8/3) rho a^3 * 1 m/s^2.
  cosim_fluid_validation(validation_disk_added_mass ${_cfg}/disk_added_mass.json ""
                         "1;2;--check-mean-drag;0.02;0.1;2.6667;0.10")
  # The implicit momentum predictor at the C-9 case's CFL 10 (docs/validation.md §7):
  # the same acceptance on the finest sphere grid, and the disk's added mass.
  set(_implicit "fluid.predictor=implicit;fluid.cfl=10")
  cosim_fluid_validation(validation_sphere_re100_144x126_implicit ${_cfg}/sphere_re100.json
                         "${_fine};${_implicit};run.dt_max_s=0.2" "1;1;--check-cd;1.087;0.02;--check-ls;0.88;0.05")
  cosim_fluid_validation(validation_disk_added_mass_implicit ${_cfg}/disk_added_mass.json "${_implicit}"
                         "1;2;--check-mean-drag;0.02;0.1;2.6667;0.10")
  # The second-order time scheme (docs/fluid.md, "Time scheme"; docs/validation.md §10): BDF2 with the
  # implicit non-orthogonal pressure term. The coarse sphere unchanged against its Heun numbers (C_D 1.0924
  # within 0.1 %, L_s 0.8455 D within 0.5 %); the disk's added mass (10 % at the 0.02 m thickness of the
  # case, 5 % for a 0.005 m disk: the excess of the 0.02 m disk is its thickness, not the time step).
  set(_bdf2 "fluid.predictor=implicit;fluid.time_scheme=bdf2;fluid.pressure.nonorthogonal_correction=true")
  cosim_fluid_validation(validation_sphere_re100_64x56_bdf2 ${_cfg}/sphere_re100.json
                         "${_coarse};${_bdf2};fluid.cfl=5;run.dt_max_s=0.2"
                         "1;1;--check-cd;1.0924;0.001;--check-ls;0.8455;0.005")
  cosim_fluid_validation(validation_disk_added_mass_bdf2 ${_cfg}/disk_added_mass.json "${_bdf2};fluid.cfl=10"
                         "1;2;--check-mean-drag;0.02;0.1;2.6667;0.10")
  cosim_fluid_validation(validation_disk_added_mass_thin_bdf2 ${_cfg}/disk_added_mass.json
                         "${_bdf2};fluid.cfl=10;fluid.grid.thickness_m=0.005;fluid.grid.first_cell_m=0.0025"
                         "1;2;--check-mean-drag;0.02;0.1;2.6667;0.05")
  # Porous disk at 1 m/s, dp = A w (docs/validation.md §8): actuator-disk theory gives the through-flow
  # ratio beta = 1 - A / (2 rho U) and C_D = 4 beta (1 - beta), valid for beta >= 0.6 (induction a <= 0.4).
  # Mean over 10-20 s: drag [N] = C_D pi / 2 within 3 %, beta within 5 %.
  cosim_fluid_validation(validation_porous_disk_beta08 ${_cfg}/porous_disk.json
                         "fluid.porosity.rated_flow_m_per_s=2.5"
                         "1;2;--check-mean-drag;10;20;1.00531;0.03;--check-through-flow;10;20;0.8;0.05")
  cosim_fluid_validation(validation_porous_disk_beta06 ${_cfg}/porous_disk.json ""
                         "1;2;--check-mean-drag;10;20;1.50796;0.03;--check-through-flow;10;20;0.6;0.05")
  # In the default suite: the fluid executable with porosity against the rigid-canopy stub, 0.3 s
  # (about 3 s of wall time), end to end through cosim: it runs and records the through-flow.
  add_test(NAME fluid_porous_disk_runs
           COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:cosim> -DWAKE=$<TARGET_FILE:sphere_wake>
                   -DCONFIG=${_cfg}/porous_disk.json -DOUT=${CMAKE_BINARY_DIR}/tests/fluid_porous_disk_runs
                   "-DSETS=run.t_end_s=0.3" "-DWAKE_ARGS=1;2;--check-through-flow;0;0.3;0.5;1.0"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_validation.cmake)
  set_tests_properties(fluid_porous_disk_runs PROPERTIES TIMEOUT 300)
endif()
