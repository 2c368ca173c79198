# Interface-level tests: real processes over real sockets, driven by Python
# (Debian's python3 with python3-zmq, numpy and h5py; scripts/setup installs them).
find_program(COSIM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT COSIM_PYTHON)
  message(FATAL_ERROR "/usr/bin/python3 not found: run scripts/setup")
endif()
foreach(suite oscillator swap faults strong_coupling structure c9_drop air design_cases robustness restart
              command_line turbulence)
  add_test(NAME interface.${suite}
           COMMAND ${COSIM_PYTHON} -m unittest -v test_${suite}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/interface)
  set_tests_properties(interface.${suite} PROPERTIES
    ENVIRONMENT "COSIM_BIN=${CMAKE_BINARY_DIR}/bin;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 300 LABELS interface)
endforeach()
set_tests_properties(interface.c9_drop interface.design_cases PROPERTIES TIMEOUT 900)
# the C-9 restart variants (Euler, BDF2, linear loads), three runs each: about 4 minutes on 2 busy cores
set_tests_properties(interface.restart PROPERTIES TIMEOUT 600)
# cosim sweep (coupler/launcher/sweep.hpp), kept apart from the list above.
add_test(NAME interface.sweep COMMAND ${COSIM_PYTHON} -m unittest -v test_sweep
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/interface)
set_tests_properties(interface.sweep PROPERTIES
  ENVIRONMENT "COSIM_BIN=${CMAKE_BINARY_DIR}/bin;PYTHONDONTWRITEBYTECODE=1" TIMEOUT 300 LABELS interface)

# The design cases run whole (docs/design-cases.md) and the C-9 drop's headline numbers
# (README); long, so behind the `validation` label.
add_test(NAME validation_design_cases
         COMMAND ${COSIM_PYTHON} -m unittest -v test_design_cases_validation.DesignCasesValidation
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/validation)
add_test(NAME validation_c9_headline
         COMMAND ${COSIM_PYTHON} -m unittest -v test_design_cases_validation.C9HeadlineNumbers
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/validation)
# Rigid bluff shells in a turbulent wake against Hoerner's drag (about 2 minutes).
add_test(NAME validation_bluff_shells
         COMMAND ${COSIM_PYTHON} -m unittest -v test_bluff_shells_validation
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/validation)
set_tests_properties(validation_design_cases validation_c9_headline validation_bluff_shells PROPERTIES
  ENVIRONMENT "COSIM_BIN=${CMAKE_BINARY_DIR}/bin;PYTHONDONTWRITEBYTECODE=1"
  TIMEOUT 7200 LABELS validation)

# cosim sweep --slurm against a real single-node Slurm that the test starts
# (munged, slurmctld, slurmd; needs root). About 30 s, so in the normal suite.
add_test(NAME cluster.slurm_sweep
         COMMAND ${COSIM_PYTHON} -m unittest -v test_slurm_sweep
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/cluster)
set_tests_properties(cluster.slurm_sweep PROPERTIES
  ENVIRONMENT "COSIM_BIN=${CMAKE_BINARY_DIR}/bin;PYTHONDONTWRITEBYTECODE=1"
  TIMEOUT 180 LABELS cluster)

# The analysis scripts on made-up run directories whose answers are known (seconds).
add_test(NAME scripts.compare_runs COMMAND ${COSIM_PYTHON} -m unittest -v test_compare_runs
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
set_tests_properties(scripts.compare_runs PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" TIMEOUT 120)
add_test(NAME scripts.terminal_window COMMAND ${COSIM_PYTHON} -m unittest -v test_terminal_window
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
set_tests_properties(scripts.terminal_window PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" TIMEOUT 120)
