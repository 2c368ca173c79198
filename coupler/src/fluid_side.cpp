// The coupling engine of the fluid side: one loop over time windows for every
// scheme (coupling_scheme.hpp). The fluid owns the time step and the end of
// the run; per window:
//   open     choose dt (PROTOCOL.md §6) and the first iterate's loads;
//   iterate  send LOADS -> (first iteration: record the window's start and
//            let the scheme prepare, implicit: checkpoint, while the structure
//            solves) -> receive STATE -> (repeat: restore) advance the flow
//            -> the scheme judges the new loads (convergence, acceleration);
//   close    the new loads and state are those of the next window's start;
// and after the last window BYE with the final loads.
//
// Restart checkpoints (checkpoints.hpp) are written at a due window's start,
// before its first LOADS and its record row: the window, the loads and state
// at its start, the initial state (start() is given it again on a restart),
// the scheme's and the solver's state. A restarted run loads them after
// start() and goes on from that window.
#include "cosim/coupler/coupling_engine.hpp"

#include "checkpoints.hpp"
#include "cosim/coupler/coupling_scheme.hpp"
#include "cosim/coupler/interface_messages.hpp"
#include "coupling_records.hpp"
#include "interface_checks.hpp"
#include "wall_clock.hpp"

namespace cosim {

using proto::MessageType;

EngineSummary run_fluid_side(const EngineContext& c, FluidAdapter& solver) {
  Participant& link = c.link;
  std::unique_ptr<FluidScheme> scheme = make_fluid_scheme(c.coupling);
  scheme->require(solver);
  EngineSummary summary;
  WallClock coupling_clock(summary.wall_coupling), solver_clock(summary.wall_solver);
  Checkpoints checkpoints(c);
  if (checkpoints.enabled() && !solver.can_save_state())
    throw CouplingError(proto::ErrorCode::SolverFailure,
                        "run.checkpoint_every_s: this fluid solver cannot save its state for a restart");
  StateArchive* resume = c.restart ? c.restart->resume : nullptr;
  TimeWindow w;
  w.t = c.run.t_start;
  InterfaceState initial, state;  // the state at step 0 (start()'s) and at the window's start
  std::vector<double> dp;         // the loads at the window's start
  // The engine's own state at a window start (saved or loaded).
  auto archive_engine = [&](StateArchive& a) {
    auto s = a.scope("engine");
    a.field("step", w.step);
    a.field("t_s", w.t);
    a.field("iterations", summary.iterations);
    a.field("dp_pa", dp);
    archive_interface_state(a, "state", state);
    archive_interface_state(a, "initial", initial);
  };
  if (resume) archive_engine(*resume), checkpoints.resume(*resume);
  const InterfaceState saved = state;

  coupling_clock.start();
  const std::size_t n = static_cast<std::size_t>(link.handshake(0, c.coupling.scheme, resume ? w.step : -1));
  state = state_from_message(link.receive_step({MessageType::State}, w.step, w.t, 0.0));
  coupling_clock.stop();
  if (resume) {
    if (!same_state(state, saved))
      link.fail(proto::ErrorCode::RestartMismatch, "the structure's state at the restart step " +
                                                       std::to_string(w.step) + " differs from the fluid's checkpoint");
  } else {
    initial = state;
  }
  InterfaceRecord record(c.recorder, n);
  scheme->create_records(c.recorder);
  solver_clock.start();
  solver.start(c.recorder, initial);
  if (resume) archive_solver_and_scheme(*resume, solver, *scheme);
  else
    dp = solver.loads().dp;  // at the start of the window
  solver_clock.stop();
  check_finite(dp, "fluid dp", w.step, n);

  for (;;) {
    const bool last = reached_end(w.t, c.run.t_end);
    if (checkpoints.due(w, last))
      checkpoints.write(w, last, [&](StateArchive& a) {
        archive_solver_and_scheme(a, solver, *scheme);
        archive_engine(a);
      });
    // Open the window.
    solver_clock.start();
    w.dt = last ? 0.0 : next_time_step(solver.stable_dt(), c.run, w.t, w.step);
    solver_clock.stop();
    // The window start's records: written while the structure solves the
    // first iteration (below), or here after the last window.
    auto record_window_start = [&] {
      if (!last && !record_due(w.step, c.run)) return;
      record.append(w.step, w.t, w.dt, state, dp);
      scheme->record();
      solver.record(w.step, w.t);
      c.recorder.end_step();
    };
    if (last) {
      record_window_start();
      c.recorder.flush();
      proto::Message bye = loads_message(MessageType::Bye, w.step, w.t, 0.0, dp);
      scheme->stamp_bye(bye);
      coupling_clock.start();
      link.send(std::move(bye));
      link.receive_step({MessageType::Bye}, w.step, w.t, -1.0);
      coupling_clock.stop();
      break;
    }
    w.open = true;
    w.iteration = 0;
    std::vector<double> x = scheme->open(w, dp), x_tilde;
    InterfaceState trial;

    // Iterate.
    for (;; ++w.iteration) {
      proto::Message loads = loads_message(MessageType::Loads, w.step, w.t, w.dt, x);
      scheme->stamp_loads(loads, w);
      coupling_clock.start();
      link.send(std::move(loads));
      if (w.iteration == 0) {
        // What the window's start needs and the structure does not wait for;
        // the flow is still at the start: nothing changes before the STATE.
        coupling_clock.stop();
        record_window_start();
        scheme->opened(solver);
        coupling_clock.start();
      }
      proto::Message reply = link.receive_step({MessageType::State}, w.step + 1, w.t + w.dt, w.dt);
      coupling_clock.stop();
      scheme->check_reply(link, reply, w);
      trial = state_from_message(reply);
      solver_clock.start();
      if (w.iteration > 0) scheme->before_repeat(solver);
      solver.advance(trial, w.t, w.dt);
      x_tilde = solver.loads().dp;
      solver_clock.stop();
      check_finite(x_tilde, "fluid dp", w.step + 1, n);
      if (!scheme->iterate_again(x, x_tilde, w)) break;
    }

    // Close it.
    scheme->close(w, dp);
    summary.iterations += w.iteration + 1;
    dp = std::move(x_tilde);
    state = std::move(trial);
    w.close();
    ProgressValues values = solver.progress();
    scheme->add_progress(values, w);
    c.progress.report(w.step, w.t, w.dt, values);
  }
  c.progress.report(w.step, w.t, 0.0, solver.progress(), true);
  scheme->finish();
  summary.steps = w.step;
  summary.t_end = w.t;
  return summary;
}

}  // namespace cosim
