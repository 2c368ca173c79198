// Interface added mass (added-mass stabilisation): each canopy node carries
// c = mu * chord * tributary length of fluid along its normal, so that
// (m I + c n n^T) a = F, while every other node is untouched.
#include "c9_test_parameters.hpp"
#include "cosim/structure/msd_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cosim::structure;

TEST(InterfaceAddedMass, AccelerationSolvesTheAugmentedMassMatrix) {
  MsdModel model(c9::c9_parameters());
  std::vector<double> y = model.initial_state();
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += 1e-3 * std::sin(0.7 * i);  // a generic state
  std::vector<double> dp(model.canopy_nodes());
  for (int k = 0; k < model.canopy_nodes(); ++k) dp[k] = 20.0 + 5.0 * k;
  model.set_pressure(dp);
  std::vector<double> plain(y.size()), augmented(y.size());
  BulgeAngleWarmStart warm = model.cold_start();
  model.rhs(0.0, y.data(), plain.data(), warm);
  model.set_interface_added_mass(std::vector<double>(model.canopy_nodes(), 1.8));
  model.rhs(0.0, y.data(), augmented.data(), warm);
  const auto& c = model.interface_added_mass();
  const auto& m = model.node_mass();
  const int n = model.canopy_nodes();
  auto position = [&](int k, double& px, double& py) {
    if (k == 0) px = 0.0, py = y[0];
    else
      px = y[2 + 4 * (k - 1)], py = y[2 + 4 * (k - 1) + 1];
  };
  for (int k = 1; k < n; ++k) {
    const int o = 2 + 4 * (k - 1);  // apex [y, v], then [x, y, u, v] per node
    double xa, ya, xb, yb;
    position(k - 1, xa, ya);
    position(k == n - 1 ? k : k + 1, xb, yb);
    const double tl = std::hypot(xb - xa, yb - ya), nx = -(yb - ya) / tl, ny = (xb - xa) / tl;
    ASSERT_GT(c[k], 0.0) << k;
    const double ax = augmented[o + 2], ay = augmented[o + 3], an = nx * ax + ny * ay;
    const double scale = m[k] * std::hypot(plain[o + 2], plain[o + 3]);
    EXPECT_NEAR(m[k] * ax + c[k] * an * nx, m[k] * plain[o + 2], 1e-10 * scale) << k;
    EXPECT_NEAR(m[k] * ay + c[k] * an * ny, m[k] * plain[o + 3], 1e-10 * scale) << k;
  }
  // Line nodes and the payload are untouched, bit for bit.
  for (std::size_t i = 2 + 4 * (model.canopy_nodes() - 1); i < y.size(); ++i) EXPECT_EQ(augmented[i], plain[i]) << i;
  EXPECT_EQ(augmented[1], plain[1]);  // the apex has no chord: no added mass
}

TEST(InterfaceAddedMass, RejectsBadInput) {
  MsdModel model(c9::c9_parameters());
  EXPECT_THROW(model.set_interface_added_mass({1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(model.set_interface_added_mass(std::vector<double>(model.canopy_nodes(), -1.0)), std::invalid_argument);
}
