// The implicit (sub-iterated) coupling scheme; see coupling_scheme.hpp and
// proto/PROTOCOL.md §13. The fluid side measures convergence and accelerates;
// the structure side follows the decision carried by each LOADS.
#include "cosim/coupling_scheme.hpp"

#include "cosim/log.hpp"
#include "scheme_common.hpp"

namespace cosim {

using namespace scheme_detail;

namespace {

class IterationRecord {
 public:
  explicit IterationRecord(Recorder& r) : r_(r) {
    iterations_ = r.series("/coupling/iterations", "1", 0, "coupling iterations of the step that ended at this time");
    residual_ = r.series("/coupling/residual", "Pa", 0, "RMS of the last loads residual of that step");
  }
  void append(long iterations, double residual) {
    r_.append(iterations_, static_cast<double>(iterations));
    r_.append(residual_, residual);
  }

 private:
  Recorder& r_;
  Recorder::SeriesId iterations_, residual_;
};

void require_checkpoints(bool can, const char* side) {
  if (!can)
    throw CouplingError(ErrorCode::SolverFailure, std::string("coupling.scheme \"implicit\" needs a ") + side +
                                                      " that can save and restore its state; this one cannot");
}

double rms(const Eigen::VectorXd& v) { return v.size() ? v.norm() / std::sqrt(static_cast<double>(v.size())) : 0.0; }

}  // namespace

SchemeSummary run_structure_implicit(const SchemeContext& c, StructureAdapter& solver) {
  require_checkpoints(solver.can_checkpoint(), "structure");
  Participant& link = c.link;
  SchemeSummary summary;
  InterfaceState state = solver.initial_state(), trial;
  const std::size_t n = state.size();
  check_state(state, 0, n);
  link.handshake(static_cast<long>(n), "implicit");
  InterfaceRecord record(c.recorder, n);
  IterationRecord iterations(c.recorder);
  long step = 0, iteration = -1;
  double t = c.run.t_start, dt = 0.0;
  bool in_step = false;
  link.send(state_message(step, t, 0.0, state));
  for (;;) {
    auto t_link = Clock::now();
    Message m = link.receive({MessageType::Loads, MessageType::Bye}, "LOADS or BYE of step " + std::to_string(step));
    summary.wall_coupling += seconds_since(t_link);
    const std::string at = std::string(proto::to_string(m.type)) + " of step " + std::to_string(m.step);
    if (in_step && m.decision == "CONVERGED") {  // the last STATE stands: the step is over
      state = trial;
      ++step;
      t += dt;
      in_step = false;
      summary.iterations += iteration + 1;
      if (record_due(step, c.run) || m.type == MessageType::Bye) iterations.append(iteration + 1, 0.0);
    }
    if (m.step != step) link.fail(ErrorCode::StepMismatch, at + ", expected step " + std::to_string(step));
    if (!same_time(m.t, t)) link.fail(ErrorCode::TimeMismatch, at + " has t = " + std::to_string(m.t));
    if (m.type == MessageType::Bye) {
      if (in_step) link.fail(ErrorCode::UnexpectedType, "BYE during the iterations of step " + std::to_string(step));
      finish_structure_side(c, solver, record, m, step, t, state);
      break;
    }
    const long k = m.iteration.value_or(-1);
    if (!in_step) {
      if (k != 0 || m.decision != "CONVERGED")
        link.fail(ErrorCode::BadMessage, at + " starts a step: needs iteration 0 and decision CONVERGED");
      if (!(m.dt > 0.0)) link.fail(ErrorCode::TimeMismatch, at + " has dt <= 0");
      dt = m.dt;
      if (record_due(step, c.run)) {
        record.append(step, t, dt, state, m.array("dp"));
        if (step == 0) iterations.append(0, 0.0);
        solver.record(step, t);
        c.recorder.end_step();
      }
      solver.save_checkpoint();
      in_step = true;
    } else {
      if (k != iteration + 1 || m.decision != "CONTINUE")
        link.fail(ErrorCode::StepMismatch, at + " has iteration " + std::to_string(k) + " (" + m.decision +
                                               "), expected iteration " + std::to_string(iteration + 1) + " (CONTINUE)");
      if (!same_time(m.dt, dt)) link.fail(ErrorCode::TimeMismatch, at + " changes dt within the step");
      solver.restore_checkpoint();
    }
    iteration = k;
    auto t_solve = Clock::now();
    trial = solver.advance(InterfaceLoads{m.array("dp")}, t, dt);
    summary.wall_solver += seconds_since(t_solve);
    check_state(trial, step + 1, n);
    Message reply = state_message(step + 1, t + dt, dt, trial);
    reply.iteration = iteration;
    t_link = Clock::now();
    link.send(std::move(reply));
    summary.wall_coupling += seconds_since(t_link);
    ProgressValues values = solver.progress();
    values["iterations"] = static_cast<double>(iteration + 1);
    c.progress.report(step + 1, t + dt, dt, values);
  }
  c.progress.report(step, t, 0.0, solver.progress(), true);
  summary.steps = step;
  summary.t_end = t;
  return summary;
}

SchemeSummary run_fluid_implicit(const SchemeContext& c, FluidAdapter& solver) {
  require_checkpoints(solver.can_checkpoint(), "fluid");
  Participant& link = c.link;
  const ImplicitSettings& settings = c.coupling.implicit;
  SchemeSummary summary;
  auto t_link = Clock::now();
  const std::size_t n = static_cast<std::size_t>(link.handshake(0, "implicit"));
  long step = 0;
  double t = c.run.t_start;
  InterfaceState state = state_from_message(link.receive_step({MessageType::State}, step, t, 0.0));
  summary.wall_coupling += seconds_since(t_link);
  InterfaceRecord record(c.recorder, n);
  IterationRecord iteration_record(c.recorder);
  auto acceleration = make_acceleration(settings.acceleration);
  auto t_solve = Clock::now();
  solver.start(c.recorder, state);
  std::vector<double> dp = solver.loads().dp;
  summary.wall_solver += seconds_since(t_solve);
  long last_iterations = 0;
  double last_residual = 0.0;
  std::vector<double> dp_before;  // the loads one step earlier, for extrapolation_order 1
  double dt_before = 0.0;
  for (;;) {
    check_finite(dp, "fluid dp", step, n);
    const bool last = reached_end(t, c.run.t_end);
    const double dt = last ? 0.0 : next_time_step(solver.stable_dt(), c.run, t, step);
    if (last || record_due(step, c.run)) {
      record.append(step, t, dt, state, dp);
      iteration_record.append(last_iterations, last_residual);
      solver.record(step, t);
      c.recorder.end_step();
    }
    if (last) {
      c.recorder.flush();
      Message bye = loads_message(MessageType::Bye, step, t, 0.0, dp);
      bye.decision = "CONVERGED";
      t_link = Clock::now();
      link.send(std::move(bye));
      link.receive_step({MessageType::Bye}, step, t, -1.0);
      summary.wall_coupling += seconds_since(t_link);
      break;
    }
    solver.save_checkpoint();
    Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(dp.data(), static_cast<Eigen::Index>(n)), x_tilde;
    // First iterate: the last step's loads, or their linear extrapolation to
    // the end of this step (a first-order predictor; the converged answer is
    // the same, only the iteration starts nearer to it).
    if (settings.extrapolation_order == 1 && dp_before.size() == n) {
      const double ratio = dt / dt_before;
      for (std::size_t i = 0; i < n; ++i) x(i) += ratio * (dp[i] - dp_before[i]);
    }
    InterfaceState trial;
    long k = 0;
    for (;; ++k) {
      std::vector<double> input(x.data(), x.data() + n);
      Message loads = loads_message(MessageType::Loads, step, t, dt, input);
      loads.iteration = k;
      loads.decision = k == 0 ? "CONVERGED" : "CONTINUE";
      t_link = Clock::now();
      link.send(std::move(loads));
      Message reply = link.receive_step({MessageType::State}, step + 1, t + dt, dt);
      summary.wall_coupling += seconds_since(t_link);
      if (reply.iteration.value_or(-1) != k)
        link.fail(ErrorCode::StepMismatch, "STATE of step " + std::to_string(step + 1) + " answers iteration " +
                                               std::to_string(reply.iteration.value_or(-1)) + ", expected " +
                                               std::to_string(k));
      trial = state_from_message(reply);
      t_solve = Clock::now();
      if (k > 0) solver.restore_checkpoint();
      solver.advance(trial, t, dt);
      std::vector<double> output = solver.loads().dp;
      summary.wall_solver += seconds_since(t_solve);
      check_finite(output, "fluid dp", step + 1, n);
      x_tilde = Eigen::Map<const Eigen::VectorXd>(output.data(), static_cast<Eigen::Index>(n));
      Eigen::VectorXd residual = x_tilde - x;
      last_residual = rms(residual);
      bool converged = k + 1 >= settings.min_iterations &&
                       (last_residual <= settings.absolute_tolerance ||
                        residual.norm() <= settings.relative_tolerance * x_tilde.norm());
      if (converged) break;
      if (k + 1 >= settings.max_iterations) {
        std::string text = "implicit coupling did not converge in " + std::to_string(settings.max_iterations) +
                           " iterations at step " + std::to_string(step) + " (t = " + std::to_string(t) +
                           " s): loads residual " + std::to_string(last_residual) + " Pa RMS";
        if (settings.stop_at_max) throw CouplingError(ErrorCode::SolverFailure, text);
        log::warn(text + "; going on (coupling.implicit.on_max_iterations = \"warn\")");
        break;
      }
      x = acceleration->next(x, x_tilde);
    }
    acceleration->end_step();
    last_iterations = k + 1;
    summary.iterations += last_iterations;
    if (settings.extrapolation_order == 1) dp_before = dp, dt_before = dt;
    dp.assign(x_tilde.data(), x_tilde.data() + n);
    state = trial;
    ++step;
    t += dt;
    ProgressValues values = solver.progress();
    values["iterations"] = static_cast<double>(last_iterations);
    c.progress.report(step, t, dt, values);
  }
  c.progress.report(step, t, 0.0, solver.progress(), true);
  if (acceleration->restarts() > 0)
    log::info("implicit coupling: " + settings.acceleration.type + " discarded its secant model " +
              std::to_string(acceleration->restarts()) + " times (an iterate's residual grew tenfold)");
  summary.steps = step;
  summary.t_end = t;
  return summary;
}

}  // namespace cosim
