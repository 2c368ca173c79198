# coupler/: the Participant (connect, handshake, exchange, timeouts), the
# coupling engine, and the cosim launcher.
add_library(cosim_coupler
  src/participant.cpp
  src/handshake.cpp
  src/interface_messages.cpp
  src/interface_checks.cpp
  src/time_window.cpp
  src/coupling_records.cpp
  src/fluid_side.cpp
  src/structure_side.cpp
  src/coupling_scheme.cpp
  src/explicit_scheme.cpp
  src/implicit_scheme.cpp
  src/convergence_measure.cpp
  src/extrapolation.cpp
  src/added_mass_correction.cpp
  src/load_interpolation.cpp
  src/acceleration/constant_relaxation.cpp
  src/acceleration/aitken.cpp
  src/acceleration/iqn_ils.cpp
  src/acceleration/make_acceleration.cpp
  src/participant_main.cpp
  src/coupling_settings.cpp
  src/progress.cpp
  src/run_status.cpp
  src/restart.cpp
  src/checkpoints.cpp)
target_include_directories(cosim_coupler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# A restart checkpoint names the source it was built from (docs/restart.md);
# the build itself is told by a hash of the executable, computed at run time.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE COSIM_SOURCE_DESCRIPTION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT COSIM_SOURCE_DESCRIPTION)
  set(COSIM_SOURCE_DESCRIPTION "unknown")
endif()
set_source_files_properties(src/restart.cpp PROPERTIES COMPILE_DEFINITIONS
                            COSIM_SOURCE_DESCRIPTION="${COSIM_SOURCE_DESCRIPTION}")
target_link_libraries(cosim_coupler PUBLIC cosim_proto cosim_common Eigen3::Eigen)

add_library(cosim_launcher STATIC launcher/launcher.cpp launcher/processes.cpp launcher/run_directory.cpp
                                   launcher/sweep.cpp)
target_include_directories(cosim_launcher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/launcher)
target_link_libraries(cosim_launcher PUBLIC cosim_coupler)
# cosim sweep runs scripts/summarize on each point (COSIM_SCRIPTS overrides it).
target_compile_definitions(cosim_launcher PRIVATE COSIM_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
add_executable(cosim launcher/main.cpp)
target_link_libraries(cosim PRIVATE cosim_launcher)

if(COSIM_BUILD_TESTS)
  add_executable(coupler_tests tests/test_participant.cpp tests/test_acceleration.cpp
                              tests/test_coupling_settings.cpp tests/test_interface_messages.cpp
                              tests/test_time_window.cpp tests/test_convergence_measure.cpp
                              tests/test_extrapolation.cpp tests/test_added_mass_correction.cpp
                              tests/test_run_status.cpp tests/test_time_window_engine.cpp tests/test_sweep.cpp
                              tests/test_load_interpolation.cpp)
  target_link_libraries(coupler_tests PRIVATE cosim_coupler cosim_launcher GTest::gtest_main Threads::Threads)
  gtest_discover_tests(coupler_tests)
endif()
