// The first iterate of an implicit window: order 1 is exact for loads linear
// in time, whatever the window lengths; order 0 and the first window hand on
// the window's starting loads.
#include "extrapolation.hpp"

#include <gtest/gtest.h>

using namespace cosim;

namespace {

// Loads linear in time, different at each node: dp_i(t) = a_i + b_i t.
std::vector<double> linear_loads(double t) { return {1.0 + 2.0 * t, -3.0 + 0.5 * t, 10.0 - 40.0 * t}; }

}  // namespace

TEST(Extrapolation, LinearOrderIsExactForLinearLoads) {
  LoadsExtrapolation e(1);
  const double dts[] = {0.01, 0.004, 0.025, 0.0125};
  double t = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double dt = dts[k];
    std::vector<double> x = e.first_iterate(linear_loads(t), dt), exact = linear_loads(t + dt);
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (k == 0) EXPECT_EQ(x[i], linear_loads(t)[i]);  // no history yet
      else
        EXPECT_NEAR(x[i], exact[i], 1e-13 * (1 + std::abs(exact[i])));
    }
    e.window_closed(linear_loads(t), dt);
    t += dt;
  }
}

TEST(Extrapolation, LinearOrderOnAKnownHistory) {
  LoadsExtrapolation e(1);
  e.window_closed({2.0}, 0.1);  // dp = 2 at the start of a 0.1 s window
  // dp = 3 at the start of a 0.05 s window: 3 + (0.05 / 0.1) (3 - 2) = 3.5.
  EXPECT_DOUBLE_EQ(e.first_iterate({3.0}, 0.05)[0], 3.5);
}

TEST(Extrapolation, ZerothOrderHandsOnTheLastLoads) {
  LoadsExtrapolation e(0);
  e.window_closed(linear_loads(0.0), 0.01);
  std::vector<double> dp = linear_loads(0.01);
  EXPECT_EQ(e.first_iterate(dp, 0.01), dp);
}
