// The load's time profile within a coupling window (MsdModel::set_pressure_ramp,
// docs/coupling.md "Loads within a window"): the C-9 chain falling under a
// smooth prescribed pressure dp(t), known to the structure only at the window
// ends t_n, as the implicit coupling gives it. Holding dp(t_n+1) over the
// window is a backward-Euler quadrature of the load: first order in the window
// dt. The ramp from dp(t_n) to dp(t_n+1) is the trapezoidal rule: second order.
// The integrator (CVODE, restarted at each window as the implicit coupling's
// checkpoint does) runs at tolerances far below both errors.
#include "c9_test_parameters.hpp"
#include "cosim/structure/cvode_integrator.hpp"
#include "cosim/structure/msd_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace cosim::structure;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEnd = 0.05;  // [s]

// A smooth pressure over the canopy: a mean push and a 10 Hz swing, larger at the skirt [Pa].
std::vector<double> pressure_at(double t, int n) {
  std::vector<double> dp(n);
  for (int k = 0; k < n; ++k) dp[k] = (30.0 + 10.0 * k / (n - 1.0)) * (1.0 + 0.5 * std::sin(2.0 * kPi * 10.0 * t));
  return dp;
}

MsdParameters tight_parameters() {
  MsdParameters p = c9::c9_parameters();
  p.integrator.relative_tolerance = 1e-11;
  p.integrator.position_tolerance = 1e-13;
  p.integrator.velocity_tolerance = 1e-11;
  return p;
}

// The state at kEnd after windows of dt, the pressure held (linear = false) or ramped.
std::vector<double> state_after_windows(double dt, bool linear) {
  MsdModel model(tight_parameters());
  const int n = model.canopy_nodes();
  std::vector<double> y = model.initial_state();
  MsdOdeSystem system(model);
  CvodeIntegrator integ(system, 0.0, y, cvode_settings(model));
  const long windows = std::lround(kEnd / dt);
  for (long i = 0; i < windows; ++i) {
    const double t = i * dt;
    if (linear)
      model.set_pressure_ramp(t, dt, pressure_at(t, n), pressure_at(t + dt, n));
    else
      model.set_pressure(pressure_at(t + dt, n));
    integ.reinit(t, integ.state_vector());
    integ.advance_to(t + dt, i);
  }
  return integ.state_vector();
}

// Largest velocity difference over the nodes [m/s] (the state's velocity entries).
double velocity_error(const MsdModel& model, const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0.0;
  for (int k = 0; k < model.nodes(); ++k) {
    const int o = model.offset(k);
    if (model.planar(k))
      e = std::max({e, std::abs(a[o + 2] - b[o + 2]), std::abs(a[o + 3] - b[o + 3])});
    else
      e = std::max(e, std::abs(a[o + 1] - b[o + 1]));
  }
  return e;
}

}  // namespace

TEST(PressureRamp, RhsFollowsTheRampInTime) {
  MsdModel model(c9::c9_parameters());
  const int n = model.canopy_nodes();
  const std::vector<double> y = model.initial_state();
  const std::vector<double> a(n, 10.0), b(n, 50.0), mid(n, 30.0);
  std::vector<double> f_ramp(y.size()), f_held(y.size());
  BulgeAngleWarmStart ramp_start = model.cold_start(), held_start = model.cold_start();
  model.set_pressure_ramp(1.0, 0.01, a, b);
  model.rhs(1.005, y.data(), f_ramp.data(), ramp_start);
  EXPECT_EQ(model.pressure(), b);  // the ramp's end
  model.set_pressure(mid);
  model.rhs(7.0, y.data(), f_held.data(), held_start);
  for (std::size_t i = 0; i < y.size(); ++i) EXPECT_NEAR(f_ramp[i], f_held[i], 1e-12 * (1.0 + std::abs(f_held[i])));
  EXPECT_THROW(model.set_pressure_ramp(0.0, 0.0, a, b), std::invalid_argument);
  EXPECT_THROW(model.set_pressure_ramp(0.0, 0.01, std::vector<double>(n - 1, 1.0), b), std::invalid_argument);
}

TEST(PressureRamp, HeldLoadsAreFirstOrderRampedSecondOrderInTheWindow) {
  const double dt = 5e-4;
  MsdModel model(c9::c9_parameters());
  const std::vector<double> reference = state_after_windows(dt / 16.0, true);
  double e_held[3], e_ramp[3];
  for (int i = 0; i < 3; ++i) {
    const double h = dt * (1 << i);  // dt, 2 dt, 4 dt
    e_held[i] = velocity_error(model, state_after_windows(h, false), reference);
    e_ramp[i] = velocity_error(model, state_after_windows(h, true), reference);
  }
  const double held_order[2] = {std::log2(e_held[2] / e_held[1]), std::log2(e_held[1] / e_held[0])};
  const double ramp_order[2] = {std::log2(e_ramp[2] / e_ramp[1]), std::log2(e_ramp[1] / e_ramp[0])};
  std::printf("velocity error at %.2f s, windows of 4dt, 2dt, dt (dt = %.1e s):\n", kEnd, dt);
  std::printf("  held   %.3e %.3e %.3e m/s, orders %.2f %.2f\n", e_held[2], e_held[1], e_held[0], held_order[0],
              held_order[1]);
  std::printf("  ramped %.3e %.3e %.3e m/s, orders %.2f %.2f\n", e_ramp[2], e_ramp[1], e_ramp[0], ramp_order[0],
              ramp_order[1]);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(held_order[i], 1.0, 0.15);
    EXPECT_NEAR(ramp_order[i], 2.0, 0.2);
  }
  EXPECT_LT(e_ramp[0], 0.1 * e_held[0]);
}
