// Both sides' engines in one process (two threads over ipc) on a model whose
// discrete solutions are known: a flat rigid interface of area A and mass m on
// a pressure spring dp = -k y, advanced by the structure with
//     v_{n+1} = v_n + (A dp / m) dt,   y_{n+1} = y_n + v_{n+1} dt.
// Explicit: dp = -k y_n, the staggered recurrence, bit for bit.
// Implicit: dp converges to -k y_{n+1}, so y_{n+1} = (y_n + v_n dt) / (1 + c dt^2),
// c = A k / m (the monolithic backward step), to the coupling tolerance.
// Loads within a window (coupling.implicit.load_interpolation): a plate that
// integrates its load exactly, held or linear in time, is first or second
// order on the spring; and on a fluid of added mass mu per area, whose
// pressure follows the wall's displacement, dp_n+1 = -mu (y_n+1 - 2 y_n +
// y_n-1)/dt^2, as a fluid moving its boundary by the structure's positions
// does, the linear loads' converged steps grow as the root of
//     (6 + r) l^2 + 4 r l + r = 0,   r = A mu / m
// (unstable for r > 3), the held loads' decay as l = -r/(2 + r); the blended
// loads (w dp_n+1 + (1 - w) dp_n held) are second order at w = 1/2, first
// order at w > 1/2 with 2w - 1 times the held loads' error, and stable on the
// added mass at any r.
#include "cosim/coupler/coupling_engine.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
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
  // exact: the load (held, or linear from dp_start) integrated exactly; else semi-implicit Euler.
  explicit RigidPlate(bool exact = false) : exact_(exact) {}
  void start(Recorder&) override {}
  InterfaceState initial_state() override { return flat(y_, v_); }
  InterfaceState advance(const InterfaceLoads& loads, double, double dt) override {
    const double a1 = kArea * loads.dp[0] / kMass;
    if (!exact_) {
      v_ += a1 * dt;
      y_ += v_ * dt;
    } else {
      const double a0 = loads.dp_start.empty() ? a1 : kArea * loads.dp_start[0] / kMass;
      y_ += v_ * dt + dt * dt * (a0 / 3.0 + a1 / 6.0);
      v_ += 0.5 * (a0 + a1) * dt;
    }
    return flat(y_, v_);
  }
  bool can_interpolate_loads() const override { return exact_; }
  void record(long, double) override {}
  bool can_checkpoint() const override { return true; }
  void save_checkpoint() override { saved_ = {y_, v_}; }
  void restore_checkpoint() override { y_ = saved_[0], v_ = saved_[1]; }

 private:
  double y_ = 0.0, v_ = kV0;
  bool exact_;
  std::array<double, 2> saved_{};
};

// dp = -k y, and with mu > 0 the added-mass pressure of the wall's last two displacements.
class PressureSpring : public FluidAdapter {
 public:
  explicit PressureSpring(double mu = 0.0) : mu_(mu) {}
  void start(Recorder&, const InterfaceState& initial) override { y_ = initial.payload_position; }
  InterfaceLoads loads() override {
    double dp = -kStiffness * y_;
    const std::size_t n = history.size();
    if (mu_ > 0.0 && n >= 1) {
      const double before = n >= 2 ? history[n - 2] : 0.0;
      const double rate_before = n >= 2 ? (before - (n >= 3 ? history[n - 3] : 0.0)) / steps[n - 2] : kV0;
      dp -= mu_ * ((history[n - 1] - before) / steps[n - 1] - rate_before) / steps[n - 1];
    }
    return {std::vector<double>(kNodes, dp)};
  }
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
  double mu_;
  double y_ = 0.0, saved_ = 0.0;
  std::size_t saved_size_ = 0;
};

ParticipantOptions options(Role role, const std::string& endpoint) {
  return test_support::participant_options(role, endpoint, "engine-test", 5.0);
}

struct Coupled {
  EngineSummary fluid, structure;
  std::vector<double> y, dt;
};

Coupled couple(const CouplingSettings& coupling, const RunSettings& run, bool exact_plate = false, double mu = 0.0) {
  static int counter = 0;
  const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(++counter);
  const std::string endpoint = "ipc:///tmp/cosim-engine-test-" + tag + ".ipc";
  const std::string dir = (std::filesystem::temp_directory_path() / ("cosim-engine-test-" + tag)).string();
  std::filesystem::create_directories(dir);
  PressureSpring fluid(mu);
  Coupled result;
  {
    Participant fluid_link(options(Role::Fluid, endpoint));
    auto structure_side = std::async(std::launch::async, [&] {
      Participant link(options(Role::Structure, endpoint));
      Recorder recorder(dir + "/structure.h5", 100);
      ProgressReporter progress("structure", run.t_end);
      RigidPlate plate(exact_plate);
      return run_structure_side(EngineContext{link, run, coupling, recorder, progress}, plate);
    });
    Recorder recorder(dir + "/fluid.h5", 100);
    ProgressReporter progress("fluid", run.t_end);
    result.fluid = run_fluid_side(EngineContext{fluid_link, run, coupling, recorder, progress}, fluid);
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
  coupling.scheme = cosim::SchemeKind::Implicit;
  coupling.implicit.relative_tolerance = 1e-12;
  coupling.implicit.absolute_tolerance = 1e-12;
  coupling.implicit.acceleration.type = cosim::AccelerationType::Aitken;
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

namespace {

// Tolerances near round-off: of the loads and of y amplified by mu/dt^2 on the added mass.
CouplingSettings implicit_settings(bool linear, double tolerance = 1e-13, double end_load_weight = 1.0) {
  CouplingSettings coupling;
  coupling.implicit.end_load_weight = end_load_weight;
  coupling.scheme = cosim::SchemeKind::Implicit;
  coupling.implicit.relative_tolerance = tolerance;
  coupling.implicit.absolute_tolerance = tolerance;
  coupling.implicit.max_iterations = 200;
  coupling.implicit.acceleration.type = cosim::AccelerationType::IqnIls;
  coupling.implicit.linear_loads = linear;
  return coupling;
}

}  // namespace

TEST(TimeWindowEngine, LinearLoadsAreSecondOrderHeldLoadsFirst) {
  const double omega = std::sqrt(kArea * kStiffness / kMass), t_end = 1.0;
  double e_held[3], e_linear[3];
  for (int i = 0; i < 3; ++i) {
    const double dt = 0.02 / (1 << i);
    const double exact = kV0 / omega * std::sin(omega * t_end);
    e_held[i] = std::abs(couple(implicit_settings(false), test_support::run_settings(t_end, dt), true).y.back() - exact);
    e_linear[i] = std::abs(couple(implicit_settings(true), test_support::run_settings(t_end, dt), true).y.back() - exact);
  }
  std::printf("spring, y(1 s) error at dt = 0.02, 0.01, 0.005 s: held %.3e %.3e %.3e, linear %.3e %.3e %.3e\n",
              e_held[0], e_held[1], e_held[2], e_linear[0], e_linear[1], e_linear[2]);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(std::log2(e_held[i] / e_held[i + 1]), 1.0, 0.1) << i;
    EXPECT_NEAR(std::log2(e_linear[i] / e_linear[i + 1]), 2.0, 0.1) << i;
  }
}

TEST(TimeWindowEngine, LinearLoadsOnADisplacementDrivenAddedMassGrowAsTheirRoot) {
  const double r = 5.0, mu = r * kMass / kArea, dt = 0.001;  // c dt^2 = 3e-5: the spring hardly moves the root
  const Coupled linear = couple(implicit_settings(true, 1e-8), test_support::run_settings(0.06, dt), true, mu);
  const Coupled held = couple(implicit_settings(false, 1e-8), test_support::run_settings(0.06, dt), true, mu);
  ASSERT_EQ(linear.y.size(), 60u);
  // The second differences of y are the added-mass pressures: their ratio is the dominant root.
  auto ratio = [](const std::vector<double>& y, std::size_t n) {
    return (y[n + 1] - 2 * y[n] + y[n - 1]) / (y[n] - 2 * y[n - 1] + y[n - 2]);
  };
  const double root = (-4.0 * r - std::sqrt(16.0 * r * r - 4.0 * (6.0 + r) * r)) / (2.0 * (6.0 + r));  // -1.519
  std::printf("added mass r = %.0f: linear loads' growth per step %.4f (root %.4f); held: y(0.06 s) = %.6f m\n", r,
              ratio(linear.y, 57), root, held.y.back());
  EXPECT_NEAR(ratio(linear.y, 57), root, 0.01);
  const double omega = std::sqrt(kArea * kStiffness / (kMass + r * kMass));  // the spring with the added mass
  EXPECT_NEAR(held.y.back(), kV0 / omega * std::sin(omega * 0.06), 1e-4);
}

TEST(TimeWindowEngine, BlendedLoadsAreSecondOrderAtHalfWeight) {
  const double omega = std::sqrt(kArea * kStiffness / kMass), t_end = 1.0;
  const double exact = kV0 / omega * std::sin(omega * t_end);
  double e_half[3], e_three_quarters[3], e_held[3];
  for (int i = 0; i < 3; ++i) {
    const RunSettings run = test_support::run_settings(t_end, 0.02 / (1 << i));
    e_half[i] = std::abs(couple(implicit_settings(false, 1e-13, 0.5), run, true).y.back() - exact);
    e_three_quarters[i] = std::abs(couple(implicit_settings(false, 1e-13, 0.75), run, true).y.back() - exact);
    e_held[i] = std::abs(couple(implicit_settings(false), run, true).y.back() - exact);
  }
  std::printf("spring, y(1 s) error at dt = 0.02, 0.01, 0.005 s: blend 1/2 %.3e %.3e %.3e, blend 3/4 %.3e %.3e %.3e\n",
              e_half[0], e_half[1], e_half[2], e_three_quarters[0], e_three_quarters[1], e_three_quarters[2]);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(std::log2(e_half[i] / e_half[i + 1]), 2.0, 0.15) << i;
    EXPECT_NEAR(std::log2(e_three_quarters[i] / e_three_quarters[i + 1]), 1.0, 0.15) << i;
  }
  EXPECT_NEAR(e_three_quarters[2] / e_held[2], 0.5, 0.05);  // 2w - 1 of the held loads' first-order error
}

TEST(TimeWindowEngine, BlendedLoadsOnADisplacementDrivenAddedMassStayOnTheSpring) {
  for (const double r : {5.0, 40.0}) {
    const double mu = r * kMass / kArea, dt = 0.001;
    const Coupled blend = couple(implicit_settings(false, 1e-8, 0.5), test_support::run_settings(0.06, dt), true, mu);
    ASSERT_EQ(blend.y.size(), 60u);
    // The spring with the added mass, as the held loads follow it (above), at every step: where the
    // linear loads' odd-even mode grows 1.52 times a step at r = 5, the blended loads' does not.
    const double omega = std::sqrt(kArea * kStiffness / (kMass + r * kMass));
    double worst = 0.0;
    for (std::size_t n = 0; n < blend.y.size(); ++n)
      worst = std::max(worst, std::abs(blend.y[n] - kV0 / omega * std::sin(omega * dt * static_cast<double>(n + 1))));
    std::printf("added mass r = %.0f: blended loads' largest departure from the spring with its added mass %.3e m\n", r,
                worst);
    EXPECT_LT(worst, 1e-4) << r;
  }
}
