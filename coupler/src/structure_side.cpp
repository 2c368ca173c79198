// The coupling engine of the structure side: one loop over time windows for
// every scheme (coupling_scheme.hpp). The structure follows the fluid's
// messages; per LOADS:
//   close    if the scheme says this message closes the open window, the
//            window's last state stands (and the scheme's load part learns it);
//   open     a window's first LOADS: check it, record the window's start, and
//            let the scheme prepare (implicit: checkpoint);
//   repeat   a later LOADS of the same window (implicit): back to its start;
//   iterate  advance with the loads the scheme gives (its load part's), send STATE;
// and the fluid's BYE ends the run with the last record row and a BYE back.
//
// Restart checkpoints (checkpoints.hpp) are written when the message of a due
// window has come and has closed the window before it: the fluid's part is
// then on disk, and this side's completes the checkpoint (the manifest). A
// restarted run loads its part after start() and before the handshake, and
// sends the state of that window's start as its first STATE.
#include "cosim/coupler/coupling_engine.hpp"

#include "checkpoints.hpp"
#include "cosim/coupler/coupling_scheme.hpp"
#include "cosim/coupler/interface_messages.hpp"
#include "coupling_records.hpp"
#include "interface_checks.hpp"
#include "wall_clock.hpp"

#include <cmath>

namespace cosim {

using proto::ErrorCode;
using proto::Message;
using proto::MessageType;

namespace {

// The answer to the fluid's BYE: the last record row (with the final loads the
// BYE carries), a flush, and this side's BYE.
void finish(const EngineContext& c, StructureAdapter& solver, InterfaceRecord& record, const Message& bye_in,
            const TimeWindow& w, const InterfaceState& state) {
  const std::size_t n = state.size();
  const std::vector<double>* dp = bye_in.find_array("dp");
  record.append(w.step, w.t, 0.0, state, dp && dp->size() == n ? *dp : std::vector<double>(n, NAN));
  solver.record(w.step, w.t);
  c.recorder.flush();
  Message bye;
  bye.type = MessageType::Bye;
  bye.step = w.step;
  bye.t = w.t;
  c.link.send(bye);
}

}  // namespace

EngineSummary run_structure_side(const EngineContext& c, StructureAdapter& solver) {
  Participant& link = c.link;
  EngineSummary summary;
  WallClock coupling_clock(summary.wall_coupling), solver_clock(summary.wall_solver);
  InterfaceState state = solver.initial_state(), trial;
  const std::size_t n = state.size();
  check_state(state, 0, n);
  std::unique_ptr<StructureScheme> scheme = make_structure_scheme(c.coupling, n);
  scheme->install(solver);
  TimeWindow w;
  w.t = c.run.t_start;
  Checkpoints checkpoints(c);
  if (checkpoints.enabled() && !solver.can_save_state())
    throw CouplingError(ErrorCode::SolverFailure,
                        "run.checkpoint_every_s: this structure solver cannot save its state for a restart");
  // The engine's own state at a window start (saved or loaded).
  auto archive_engine = [&](StateArchive& a) {
    auto s = a.scope("engine");
    a.field("step", w.step);
    a.field("t_s", w.t);
    a.field("iterations", summary.iterations);
    archive_interface_state(a, "state", state);
  };
  StateArchive* resume = c.restart ? c.restart->resume : nullptr;
  if (resume) {
    archive_solver_and_scheme(*resume, solver, *scheme);
    archive_engine(*resume);
    checkpoints.resume(*resume);
  }

  coupling_clock.start();
  link.handshake(static_cast<long>(n), c.coupling.scheme, resume ? w.step : -1);
  InterfaceRecord record(c.recorder, n);
  scheme->create_records(c.recorder);
  link.send(state_message(w.step, w.t, 0.0, state));
  coupling_clock.stop();

  for (;;) {
    coupling_clock.start();
    Message m = link.receive({MessageType::Loads, MessageType::Bye},
                             [&] { return "LOADS or BYE of step " + std::to_string(w.step); });
    coupling_clock.stop();

    // Close the window: its last STATE stands.
    if (w.open && scheme->closes_window(m)) {
      scheme->window_closed(state, trial, w.dt);
      state = trial;
      const long iterations = w.iteration + 1;
      summary.iterations += iterations;
      w.close();
      scheme->closed(w, iterations, m, c.run);
    }
    if (m.step != w.step) link.fail(ErrorCode::StepMismatch, describe(m) + ", expected step " + std::to_string(w.step));
    if (!same_time(m.t, w.t)) link.fail(ErrorCode::TimeMismatch, describe(m) + " has t = " + std::to_string(m.t));
    if (!w.open && checkpoints.due(w, m.type == MessageType::Bye))
      checkpoints.write(w, m.type == MessageType::Bye, [&](StateArchive& a) {
        archive_solver_and_scheme(a, solver, *scheme);
        archive_engine(a);
      });
    if (m.type == MessageType::Bye) {
      if (w.open) link.fail(ErrorCode::UnexpectedType, "BYE during the iterations of step " + std::to_string(w.step));
      finish(c, solver, record, m, w, state);
      break;
    }

    if (!w.open) {  // open the window
      scheme->check_open(link, m);
      if (!(m.dt > 0.0)) link.fail(ErrorCode::TimeMismatch, describe(m) + " has dt <= 0");
      w.dt = m.dt;
      if (record_due(w.step, c.run)) {
        record.append(w.step, w.t, w.dt, state, m.array("dp"));
        scheme->record_open(w);
        solver.record(w.step, w.t);
        c.recorder.end_step();
      }
      scheme->opened(solver);
      w.open = true;
      w.iteration = 0;
    } else {  // repeat it
      scheme->repeat(link, solver, m, w);
      w.iteration = scheme->iteration_of(m);
    }

    // Iterate.
    solver_clock.start();
    trial = solver.advance(scheme->window_loads(loads_from_message(m)), w.t, w.dt);
    solver_clock.stop();
    check_state(trial, w.step + 1, n);
    Message reply = state_message(w.step + 1, w.t + w.dt, w.dt, trial);
    scheme->stamp_state(reply, w);
    coupling_clock.start();
    link.send(std::move(reply));
    coupling_clock.stop();
    ProgressValues values = solver.progress();
    scheme->add_progress(values, w);
    c.progress.report(w.step + 1, w.t + w.dt, w.dt, values);
  }
  c.progress.report(w.step, w.t, 0.0, solver.progress(), true);
  summary.steps = w.step;
  summary.t_end = w.t;
  return summary;
}

}  // namespace cosim
