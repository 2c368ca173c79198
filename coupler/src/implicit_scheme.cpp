// The implicit (serial sub-iterated) scheme (PROTOCOL.md §13): both sides
// checkpoint at the window's start and return to it for each repetition; the
// fluid side starts from the extrapolated loads, measures convergence and
// accelerates; the structure side follows the iteration and decision each
// LOADS carries, and (coupling.implicit.load_interpolation "linear" or
// "blend") gives the structure the loads within the window through its load
// part (load_interpolation.hpp).
#include "cosim/coupler/coupling_scheme.hpp"

#include "cosim/common/log.hpp"
#include "cosim/coupler/acceleration.hpp"
#include "cosim/coupler/convergence_measure.hpp"
#include "cosim/coupler/extrapolation.hpp"
#include "cosim/coupler/interface_messages.hpp"
#include "cosim/coupler/load_interpolation.hpp"
#include "coupling_records.hpp"

#include <Eigen/Dense>

namespace cosim {
namespace {

using proto::ErrorCode;
using proto::Message;

void require_checkpoints(bool can, const char* side) {
  if (!can)
    throw CouplingError(ErrorCode::SolverFailure, std::string("coupling.scheme \"implicit\" needs a ") + side +
                                                      " that can save and restore its state; this one cannot");
}

Eigen::VectorXd to_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

class ImplicitFluid : public FluidScheme {
 public:
  explicit ImplicitFluid(const ImplicitSettings& settings)
      : settings_(settings),
        measure_(settings),
        extrapolation_(settings.extrapolation_order, settings.extrapolate_from_accepted),
        acceleration_(make_acceleration(settings.acceleration)) {}

  const char* name() const override { return "implicit"; }
  void require(const FluidAdapter& solver) const override { require_checkpoints(solver.can_checkpoint(), "fluid"); }
  void create_records(Recorder& recorder) override { record_ = std::make_unique<IterationRecord>(recorder); }
  void record() override { record_->append(last_iterations_, last_residual_); }

  std::vector<double> open(const TimeWindow& w, const std::vector<double>& dp) override {
    return extrapolation_.first_iterate(dp, w.dt);
  }
  void opened(FluidAdapter& solver) override { solver.save_checkpoint(); }

  void stamp_loads(Message& loads, const TimeWindow& w) const override {
    loads.iteration = w.iteration;
    set_decision(loads, w.iteration == 0 ? Decision::Converged : Decision::Continue);
  }
  void stamp_bye(Message& bye) const override { set_decision(bye, Decision::Converged); }

  void check_reply(Participant& link, const Message& reply, const TimeWindow& w) const override {
    if (reply.iteration.value_or(-1) != w.iteration)
      link.fail(ErrorCode::StepMismatch, "STATE of step " + std::to_string(w.step + 1) + " answers iteration " +
                                             std::to_string(reply.iteration.value_or(-1)) + ", expected " +
                                             std::to_string(w.iteration));
  }

  void before_repeat(FluidAdapter& solver) override { solver.restore_checkpoint(); }

  bool iterate_again(std::vector<double>& x, const std::vector<double>& x_tilde, const TimeWindow& w) override {
    // Owned (aligned) vectors, so that the norms reduce in one fixed order.
    const Eigen::VectorXd input = to_vector(x), output = to_vector(x_tilde);
    ConvergenceMeasure::Result result = measure_.measure(input, output, w.iteration, w.step, w.t);
    last_residual_ = result.rms;
    if (result.verdict != ConvergenceMeasure::Verdict::Continue) {
      accepted_ = x;
      return false;
    }
    Eigen::VectorXd next = acceleration_->next(input, output);
    x.assign(next.data(), next.data() + next.size());
    return true;
  }

  void close(const TimeWindow& w, const std::vector<double>& dp) override {
    acceleration_->end_step();
    last_iterations_ = w.iteration + 1;
    extrapolation_.window_closed(dp, w.dt, accepted_);
  }

  void add_progress(ProgressValues& values, const TimeWindow&) const override {
    values["iterations"] = static_cast<double>(last_iterations_);
  }

  void archive(StateArchive& a) override {
    auto s = a.scope("implicit");
    a.field("last_iterations", last_iterations_);
    a.field("last_residual_pa", last_residual_);
    extrapolation_.archive(a);
    acceleration_->archive(a);
  }

  void finish() const override {
    if (acceleration_->restarts() > 0)
      log::info(std::string("implicit coupling: ") + to_string(settings_.acceleration.type) +
                " discarded its secant model " + std::to_string(acceleration_->restarts()) +
                " times (an iterate's residual grew tenfold)");
  }

 private:
  const ImplicitSettings& settings_;
  ConvergenceMeasure measure_;
  LoadsExtrapolation extrapolation_;
  std::unique_ptr<Acceleration> acceleration_;
  std::unique_ptr<IterationRecord> record_;
  long last_iterations_ = 0;      // of the last closed window
  double last_residual_ = 0.0;    // [Pa] RMS of its last residual
  std::vector<double> accepted_;  // [Pa] the iterate this window accepted (the structure's loads)
};

class ImplicitStructure : public StructureScheme {
 public:
  using StructureScheme::StructureScheme;
  const char* name() const override { return "implicit"; }
  void create_records(Recorder& recorder) override { record_ = std::make_unique<IterationRecord>(recorder); }
  // CONVERGED: the last STATE stands.
  bool closes_window(const Message& next) const override { return decision_of(next) == Decision::Converged; }
  long iteration_of(const Message& loads) const override { return loads.iteration.value_or(-1); }

  void check_open(Participant& link, const Message& loads) const override {
    if (iteration_of(loads) != 0 || decision_of(loads) != Decision::Converged)
      link.fail(ErrorCode::BadMessage, describe(loads) + " starts a step: needs iteration 0 and decision CONVERGED");
  }

  void record_open(const TimeWindow& w) override {
    if (w.step == 0) record_->append(0, 0.0);
  }
  void opened(StructureAdapter& solver) override { solver.save_checkpoint(); }

  void repeat(Participant& link, StructureAdapter& solver, const Message& loads, const TimeWindow& w) override {
    const long k = iteration_of(loads);
    if (k != w.iteration + 1 || decision_of(loads) != Decision::Continue)
      link.fail(ErrorCode::StepMismatch, describe(loads) + " has iteration " + std::to_string(k) + " (" +
                                             to_string(decision_of(loads)) + "), expected iteration " +
                                             std::to_string(w.iteration + 1) + " (CONTINUE)");
    if (!same_time(loads.dt, w.dt)) link.fail(ErrorCode::TimeMismatch, describe(loads) + " changes dt within the step");
    solver.restore_checkpoint();
  }

  void stamp_state(Message& state, const TimeWindow& w) const override { state.iteration = w.iteration; }

  void closed(const TimeWindow& w, long iterations, const Message& next, const RunSettings& run) override {
    if (record_due(w.step, run) || next.type == proto::MessageType::Bye) record_->append(iterations, 0.0);
  }

  void add_progress(ProgressValues& values, const TimeWindow& w) const override {
    values["iterations"] = static_cast<double>(w.iteration + 1);
  }

 protected:
  void require(const StructureAdapter& solver) const override {
    require_checkpoints(solver.can_checkpoint(), "structure");
  }

 private:
  std::unique_ptr<IterationRecord> record_;
};

}  // namespace

std::unique_ptr<FluidScheme> make_implicit_fluid_scheme(const ImplicitSettings& settings) {
  return std::make_unique<ImplicitFluid>(settings);
}
std::unique_ptr<StructureScheme> make_implicit_structure_scheme(const ImplicitSettings& settings) {
  return std::make_unique<ImplicitStructure>(make_load_interpolation(settings));
}

}  // namespace cosim
