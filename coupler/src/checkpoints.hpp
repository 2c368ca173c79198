// The engine's restart checkpoints (cosim/coupler/restart.hpp, docs/restart.md): when
// a window start is due for one, and the writing of this side's part (and, on
// the structure side, the manifest that completes the checkpoint).
#pragma once

#include "cosim/common/recorder.hpp"
#include "cosim/common/state_archive.hpp"
#include "cosim/coupler/coupling_engine.hpp"
#include "cosim/coupler/interface_state.hpp"
#include "cosim/coupler/time_window.hpp"

#include <functional>

namespace cosim {

class Checkpoints {
 public:
  explicit Checkpoints(const EngineContext& c);
  bool enabled() const { return plan_ != nullptr && every_ > 0.0; }
  // Window w (its start) is due: the first at or after the next multiple of
  // run.checkpoint_every_s from t_start, or the run's last (`last`). Both
  // sides decide alike: their t are the same binary64 sums (PROTOCOL.md §6).
  bool due(const TimeWindow& w, bool last) const;
  // Writes this side's part of the checkpoint of window w: the schedule, then
  // `fill` (engine, scheme, solver), then the rows of the records. The
  // structure, which writes second, then writes the manifest and removes all
  // but the two newest complete checkpoints.
  void write(const TimeWindow& w, bool last, const std::function<void(StateArchive&)>& fill);
  // On restart: the schedule as it was.
  void resume(StateArchive& a);

 private:
  void write_manifest(const std::string& dir, const TimeWindow& w, bool last, const nlohmann::json& own) const;
  void prune(long step) const;

  const RestartPlan* plan_;
  Recorder& recorder_;
  double t_start_, every_;
  long next_ = 1;  // the next checkpoint is at t_start + next_ * every
};

// The solver's and the scheme's parts of a checkpoint (saved or loaded).
template <class Solver, class Scheme>
void archive_solver_and_scheme(StateArchive& a, Solver& solver, Scheme& scheme) {
  {
    auto s = a.scope("solver");
    solver.archive_state(a);
  }
  auto s = a.scope("scheme");
  scheme.archive(a);
}

// The rows of each series of the records at the checkpoint (entry recorder/rows).
Recorder::RowCounts checkpoint_rows(StateArchive& a);

}  // namespace cosim
