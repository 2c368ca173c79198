// The case file's "run" section: how long to simulate and how to record.
// Read by the launcher and by every participant from the same case file.
#pragma once

#include "cosim/common/config.hpp"

namespace cosim {

struct RunSettings {
  double t_start = 0.0;   // run.t_start_s [s]
  double t_end = 0.0;     // run.t_end_s [s], required
  double dt_max = 0.0;    // run.dt_max_s [s], required: cap on the coupling step
  int record_every = 1;   // run.record_every [steps]: write one record every N coupling steps
  int flush_every = 100;  // run.flush_every [records]: write the file to disk every N records
  // run.checkpoint_every_s [s]: a restart checkpoint at the first window start
  // at or after each multiple of it from t_start, and at the end (0: none;
  // docs/restart.md).
  double checkpoint_every = 0.0;

  // Limits checked by parse(), naming run.dt_max_s: a step is at least this
  // fraction of the largest |t| of the run (the protocol's time tolerance), and
  // a run takes at most this many steps of dt_max_s.
  static constexpr double kMinRelativeStep = 1e-9;
  static constexpr double kMaxSteps = 1e8;

  static RunSettings parse(const Config& run);
};

}  // namespace cosim
