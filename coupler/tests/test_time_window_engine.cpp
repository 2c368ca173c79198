// Both sides' engines in one process (two threads over ipc) on a model whose
// discrete solutions are known: a flat rigid interface of area A and mass m on
// a pressure spring dp = -k y, advanced by the structure with
//     v_{n+1} = v_n + (A dp / m) dt,   y_{n+1} = y_n + v_{n+1} dt.
// Explicit: dp = -k y_n, the staggered recurrence, bit for bit.
// Implicit: dp converges to -k y_{n+1}, so y_{n+1} = (y_n + v_n dt) / (1 + c dt^2),
// c = A k / m (the monolithic backward step), to the coupling tolerance.
#include "cosim/coupler/coupling_scheme.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <future>
#include <limits>

using namespace cosim;

namespace {

constexpr double kArea = 2.0, kMass = 3.0, kStiffness = 40.0, kV0 = 0.5;
constexpr std::size_t kNodes = 3;

InterfaceState flat(double y, double v) {
  InterfaceState s;
  for (std::size_t i = 0; i < kNodes; ++i) {
    s.x.push_back(static_cast<double>(i));
    s.y.push_back(y);
    s.u.push_back(0.0);
    s.v.push_back(v);
  }
  s.payload_position = y, s.payload_velocity = v;
  return s;
}

class RigidPlate : public StructureAdapter {
 public:
  void start(Recorder&) override {}
  InterfaceState initial_state() override { return flat(y_, v_); }
  InterfaceState advance(const InterfaceLoads& loads, double, double dt) override {
    v_ += kArea * loads.dp[0] / kMass * dt;
    y_ += v_ * dt;
    return flat(y_, v_);
  }
  void record(long, double) override {}
  bool can_checkpoint() const override { return true; }
  void save_checkpoint() override { saved_ = {y_, v_}; }
  void restore_checkpoint() override { y_ = saved_[0], v_ = saved_[1]; }

 private:
  double y_ = 0.0, v_ = kV0;
  std::array<double, 2> saved_{};
};

class PressureSpring : public FluidAdapter {
 public:
  void start(Recorder&, const InterfaceState& initial) override { y_ = initial.payload_position; }
  InterfaceLoads loads() override { return {std::vector<double>(kNodes, -kStiffness * y_)}; }
  double stable_dt() override { return std::numeric_limits<double>::infinity(); }
  void advance(const InterfaceState& next, double, double dt) override {
    y_ = next.payload_position;
    history.push_back(y_);
    steps.push_back(dt);
  }
  void record(long, double) override {}
  bool can_checkpoint() const override { return true; }
  void save_checkpoint() override { saved_ = y_, saved_size_ = history.size(); }
  void restore_checkpoint() override { y_ = saved_, history.resize(saved_size_), steps.resize(saved_size_); }
  std::vector<double> history, steps;  // y at the end of each window (the converged iterate), and its dt

 private:
  double y_ = 0.0, saved_ = 0.0;
  std::size_t saved_size_ = 0;
};

ParticipantOptions options(Role role, const std::string& endpoint) {
  return test_support::participant_options(role, endpoint, "engine-test", 5.0);
}

struct Coupled {
  SchemeSummary fluid, structure;
  std::vector<double> y, dt;
};

Coupled couple(const CouplingSettings& coupling, const RunSettings& run) {
  static int counter = 0;
  const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(++counter);
  const std::string endpoint = "ipc:///tmp/cosim-engine-test-" + tag + ".ipc";
  const std::string dir = (std::filesystem::temp_directory_path() / ("cosim-engine-test-" + tag)).string();
  std::filesystem::create_directories(dir);
  PressureSpring fluid;
  Coupled result;
  {
    Participant fluid_link(options(Role::Fluid, endpoint));
    auto structure_side = std::async(std::launch::async, [&] {
      Participant link(options(Role::Structure, endpoint));
      Recorder recorder(dir + "/structure.h5", 100);
      ProgressReporter progress("structure", run.t_end);
      RigidPlate plate;
      return run_structure_side(SchemeContext{link, run, coupling, recorder, progress}, plate);
    });
    Recorder recorder(dir + "/fluid.h5", 100);
    ProgressReporter progress("fluid", run.t_end);
    result.fluid = run_fluid_side(SchemeContext{fluid_link, run, coupling, recorder, progress}, fluid);
    result.structure = structure_side.get();
  }
  std::filesystem::remove_all(dir);
  result.y = fluid.history;
  result.dt = fluid.steps;
  return result;
}

}  // namespace

TEST(TimeWindowEngine, ExplicitIsTheStaggeredRecurrence) {
  CouplingSettings coupling;  // explicit
  const double dt = 0.01;
  Coupled run = couple(coupling, test_support::run_settings(0.5, dt));
  ASSERT_EQ(run.fluid.steps, 50);
  EXPECT_EQ(run.structure.steps, 50);
  ASSERT_EQ(run.y.size(), 50u);
  double y = 0.0, v = kV0;
  for (std::size_t n = 0; n < run.y.size(); ++n) {
    EXPECT_NEAR(run.dt[n], dt, 1e-15);  // the last two split the rest of t_end evenly
    v += kArea * (-kStiffness * y) / kMass * run.dt[n];
    y += v * run.dt[n];
    EXPECT_EQ(run.y[n], y) << "step " << n;
  }
}

TEST(TimeWindowEngine, ImplicitConvergesToTheMonolithicStep) {
  CouplingSettings coupling;
  coupling.scheme = "implicit";
  coupling.implicit.relative_tolerance = 1e-12;
  coupling.implicit.absolute_tolerance = 1e-12;
  coupling.implicit.acceleration.type = "aitken";
  const double dt = 0.05, c = kArea * kStiffness / kMass;  // c dt^2 = 0.067: Gauss-Seidel alone would converge slowly
  Coupled run = couple(coupling, test_support::run_settings(1.0, dt));
  ASSERT_EQ(run.fluid.steps, 20);
  EXPECT_GT(run.fluid.iterations, 2 * run.fluid.steps);  // it did iterate
  EXPECT_EQ(run.structure.iterations, run.fluid.iterations);
  double y = 0.0, v = kV0;
  for (long n = 0; n < run.fluid.steps; ++n) {
    const double h = run.dt[static_cast<std::size_t>(n)];
    const double next = (y + v * h) / (1 + c * h * h);
    v = (next - y) / h;
    y = next;
    EXPECT_NEAR(run.y[static_cast<std::size_t>(n)], y, 1e-10) << "step " << n;
  }
}
