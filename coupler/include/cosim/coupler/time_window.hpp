// The coupling engine's time window: the step [t, t + dt] both sides are in,
// and the fluid's choice of its length (proto/PROTOCOL.md §5, §6).
//
// This is all the engine itself knows about where the run is; a restart
// checkpoint saves it with the scheme's own state (the acceleration's
// history, the extrapolation's last loads, the added-mass correction).
#pragma once

#include "cosim/common/run_settings.hpp"

namespace cosim {

struct TimeWindow {
  long step = 0;        // index of the window; the state at its start is state `step`
  double t = 0.0;       // [s] its start
  double dt = 0.0;      // [s] its length (0 until the fluid has chosen it)
  bool open = false;    // between the first LOADS of the window and its close
  long iteration = -1;  // of the last exchange in this window, from 0

  // The window has converged: the next starts at its end (t + dt in binary64,
  // PROTOCOL.md §6).
  void close() {
    ++step;
    t += dt;
    open = false;
  }
};

// t has reached t_end up to the rounding of the additions that led to it.
bool reached_end(double t, double t_end);

// PROTOCOL.md §6: h = min(stable, run.dt_max); end on t_end, splitting the last
// two windows evenly rather than leave a sliver. `stable` is the fluid's own
// limit (+inf: none); a non-positive or NaN one is a solver failure.
double next_time_step(double stable, const RunSettings& run, double t, long step);

// Records are written every run.record_every windows.
inline bool record_due(long step, const RunSettings& run) { return step % run.record_every == 0; }

}  // namespace cosim
