// The MSD model keeps no memory between evaluations: the bulge angles' Newton
// start is an argument (BulgeAngleWarmStart), so f(t, y, warm start) is a
// function of its arguments. The same (t, y, warm start) gives the same rates
// and the same roots bit for bit, whatever was evaluated before and on which
// model object; and the start moves f only within the Newton tolerance of the
// roots (1e-12 relative, bulge_angle.cpp).
#include "c9_test_parameters.hpp"
#include "cosim/structure/msd_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace cosim::structure;

namespace {

// A generic bulged state: the initial cone cap moved off its rest shape and
// set moving, under a pressure that varies along the meridian.
struct Loaded {
  std::vector<double> y, dp;
};

Loaded loaded_state(const MsdModel& model, double phase) {
  Loaded s;
  s.y = model.initial_state();
  for (std::size_t i = 0; i < s.y.size(); ++i) s.y[i] += 2e-3 * std::sin(0.7 * i + phase);
  for (int k = 0; k < model.canopy_nodes(); ++k) s.dp.push_back(60.0 + 25.0 * std::cos(0.2 * k + phase));
  return s;
}

}  // namespace

TEST(BulgeAngleWarmStart, SameArgumentsGiveTheSameRatesWhateverCameBefore) {
  MsdModel model(c9::c9_parameters());
  const Loaded s = loaded_state(model, 0.0);
  model.set_pressure(s.dp);
  const double t = 0.125;
  std::vector<double> first(s.y.size()), again(s.y.size()), fresh(s.y.size());

  // The start: the roots of a nearby state, as an integrator's previous call leaves them.
  BulgeAngleWarmStart start = model.cold_start();
  {
    std::vector<double> near = s.y, f(s.y.size());
    for (double& v : near) v *= 1.0 + 1e-4;
    model.rhs(t, near.data(), f.data(), start);
  }
  BulgeAngleWarmStart roots_first = start;
  model.rhs(t, s.y.data(), first.data(), roots_first);

  // Earlier calls of every kind on the same model: other states, other starts, diagnostics.
  for (double phase : {0.4, 1.3, 2.9}) {
    const Loaded other = loaded_state(model, phase);
    BulgeAngleWarmStart w = model.cold_start();
    std::vector<double> f(other.y.size());
    model.rhs(t + phase, other.y.data(), f.data(), w);
    model.rhs(t, other.y.data(), f.data(), w);
    (void)model.diagnose(other.y.data(), w);
  }
  BulgeAngleWarmStart roots_again = start;
  model.rhs(t, s.y.data(), again.data(), roots_again);
  for (std::size_t i = 0; i < first.size(); ++i) ASSERT_EQ(again[i], first[i]) << "component " << i;
  EXPECT_EQ(roots_again.psi, roots_first.psi);

  // A model that never evaluated anything gives an identical result.
  MsdModel other(c9::c9_parameters());
  other.set_pressure(s.dp);
  BulgeAngleWarmStart roots_fresh = start;
  other.rhs(t, s.y.data(), fresh.data(), roots_fresh);
  for (std::size_t i = 0; i < first.size(); ++i) ASSERT_EQ(fresh[i], first[i]) << "component " << i;
  EXPECT_EQ(roots_fresh.psi, roots_first.psi);

  // diagnose() is the same evaluation: from the same start, the same roots and payload acceleration.
  BulgeAngleWarmStart roots_diagnosed = start;
  const MsdDiagnostics d = model.diagnose(s.y.data(), roots_diagnosed);
  EXPECT_EQ(roots_diagnosed.psi, roots_first.psi);
  EXPECT_EQ(d.payload_acceleration, first[model.payload_offset() + 1]);
}

TEST(BulgeAngleWarmStart, TheStartMovesTheRatesOnlyWithinTheNewtonTolerance) {
  MsdModel model(c9::c9_parameters());
  const Loaded s = loaded_state(model, 0.0);
  model.set_pressure(s.dp);
  std::vector<double> cold(s.y.size()), warm(s.y.size());
  BulgeAngleWarmStart from_cold = model.cold_start();
  model.rhs(0.0, s.y.data(), cold.data(), from_cold);
  // Every canopy node bulges (0 < psi < pi): the Newton solve ran at each.
  for (int k = 1; k < model.canopy_nodes(); ++k) {
    EXPECT_GT(from_cold.psi[k], 0.0) << k;
    EXPECT_LT(from_cold.psi[k], 3.14159265358979) << k;
  }
  // From a start 1 % off the roots: the same roots and rates to the solve's tolerance.
  BulgeAngleWarmStart from_off = from_cold;
  for (int k = 1; k < model.canopy_nodes(); ++k) from_off.psi[k] *= 1.01;
  model.rhs(0.0, s.y.data(), warm.data(), from_off);
  for (int k = 1; k < model.canopy_nodes(); ++k)
    EXPECT_NEAR(from_off.psi[k], from_cold.psi[k], 1e-11 * from_cold.psi[k]);
  double scale = 0.0;
  for (double v : cold) scale = std::max(scale, std::abs(v));
  for (std::size_t i = 0; i < cold.size(); ++i) EXPECT_NEAR(warm[i], cold[i], 1e-10 * scale) << "component " << i;
}

TEST(BulgeAngleWarmStart, AStartOfTheWrongSizeIsRefused) {
  MsdModel model(c9::c9_parameters());
  const std::vector<double> y = model.initial_state();
  std::vector<double> f(y.size());
  BulgeAngleWarmStart wrong{std::vector<double>(3, -1.0)};
  EXPECT_THROW(model.rhs(0.0, y.data(), f.data(), wrong), std::invalid_argument);
}
