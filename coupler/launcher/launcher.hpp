// The cosim launcher: validates a case, prepares the run directory, starts the
// two participants, shows their progress and stops them together.
#pragma once

#include "cosim/common/config.hpp"
#include "cosim/common/run_settings.hpp"
#include "cosim/coupler/coupling_settings.hpp"

#include <string>
#include <vector>

namespace cosim::launcher {

struct CaseSummary {
  RunSettings run;
  CouplingSettings coupling;
  std::string fluid_executable, structure_executable;  // resolved paths
  std::string description;
};

// Validates the sections the launcher owns and resolves the executables; the
// participants' own sections are checked by `EXE --validate`.
CaseSummary validate_case(const Config& root);

// Runs `EXE --case FILE --validate` for both participants; returns their
// messages (empty when both accept the case), and a message naming both paths
// when the air the two report reading differs (cosim/common/air_settings.hpp).
// `shown_case_file` is the name their messages give the case: the user's file,
// not the resolved copy they read (environment COSIM_CASE_NAME).
std::string validate_participants(const CaseSummary& c, const std::string& resolved_case_file,
                                  const std::string& case_dir, const std::string& shown_case_file);

struct LaunchOptions {
  std::string run_dir;
  std::string resolved_case_file;  // inside run_dir
  std::string scratch_dir;         // holds the ipc sockets
  std::string case_dir;            // directory of the original case file (relative paths)
  std::string restart_dir;         // a checkpoint both participants continue from (cosim restart)
};

// Starts both, supervises them, returns the launcher's exit status.
int launch(const CaseSummary& c, const LaunchOptions& options);

// Finds an executable named by a case file: a path, a sibling of cosim, or on PATH.
std::string find_executable(const std::string& name);

// cosim restart: the complete checkpoint of RUN_DIR that continues its case
// `root` (run.t_end_s possibly changed); throws std::runtime_error saying why
// none can: no complete checkpoint, a finished run not extended, or a
// checkpoint of another build, case or protocol version (restart.hpp).
std::string checkpoint_to_continue(const std::string& run_dir, const Config& root, const CaseSummary& c);

}  // namespace cosim::launcher
