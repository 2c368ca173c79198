// The coupling engine: one time-window loop per side, the scheme chosen by
// coupling.scheme (docs/coupling.md, "The engine").
//
// "explicit": the serial staggered scheme (the paper's "Coupling" section,
// proto/PROTOCOL.md §5), optionally with added-mass stabilisation. Each step n:
//   1. fluid sends LOADS(n, t_n, dt_n, dp at the structure nodes);
//   2. structure advances t_n -> t_n + dt_n, sends STATE(n+1);
//   3. fluid moves its surface and grid to STATE(n+1), advances to t_{n+1}.
// The fluid chooses dt_n = min(its stable step, run.dt_max_s, t_end - t_n) and
// ends the run with BYE, which carries the loads at the final time.
//
// "implicit": the same exchange repeated within each step until the loads
// converge (proto/PROTOCOL.md §13): LOADS(n, iteration k) carry the estimate of
// the loads at t_{n+1}, both sides return to their checkpoint of t_n before each
// repetition, and the fluid side accelerates the iteration (acceleration.hpp).
// A record row k then holds the converged loads at t_k.
//
// Both sides write the same interface record to their HDF5 file:
//   /time [s], /step, /dt [s] (the step that follows; 0 on the last row),
//   /interface/x, /interface/y [m], /interface/u, /interface/v [m/s],
//   /interface/dp [Pa], /interface/payload_position [m],
//   /interface/payload_velocity [m/s], /interface/payload_force [N].
//
// The parts, one file each in coupler/src/: fluid_side.cpp and
// structure_side.cpp (the loops), coupling_scheme.hpp with
// explicit_scheme.cpp and implicit_scheme.cpp (the schemes, each of its
// parts: convergence_measure, extrapolation, acceleration/, and the load
// parts added_mass_correction and load_interpolation), time_window,
// coupling_records; the messages in interface_messages.hpp.
#pragma once

#include "cosim/common/recorder.hpp"
#include "cosim/common/run_settings.hpp"
#include "cosim/common/state_archive.hpp"
#include "cosim/coupler/adapters.hpp"
#include "cosim/coupler/coupling_settings.hpp"
#include "cosim/coupler/interface_messages.hpp"
#include "cosim/coupler/participant.hpp"
#include "cosim/coupler/progress.hpp"
#include "cosim/coupler/restart.hpp"

namespace cosim {

struct EngineSummary {
  long steps = 0;
  long iterations = 0;  // coupling iterations in all steps (explicit: one a step)
  double t_end = 0.0;
  double wall_solver = 0.0;    // [s] inside the adapter
  double wall_coupling = 0.0;  // [s] sending, receiving, waiting for the peer
};

// Restart checkpoints (cosim/coupler/restart.hpp, docs/restart.md): where to write
// them (run.checkpoint_every_s > 0), and the part a restarted run continues from.
struct RestartPlan {
  std::string run_dir;
  RestartIdentity identity;
  StateArchive* resume = nullptr;  // this side's part of the checkpoint, when restarting
};

struct EngineContext {
  Participant& link;
  const RunSettings& run;
  const CouplingSettings& coupling;
  Recorder& recorder;
  ProgressReporter& progress;
  const RestartPlan* restart = nullptr;  // none: no checkpoints, a new run
};

// The engine of each side, from the handshake to the BYE.
EngineSummary run_structure_side(const EngineContext& c, StructureAdapter& solver);
EngineSummary run_fluid_side(const EngineContext& c, FluidAdapter& solver);

}  // namespace cosim
