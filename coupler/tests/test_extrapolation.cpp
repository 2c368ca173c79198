// The first iterate of an implicit window: order 1 is exact for loads linear
// in time and order 2 for loads quadratic in time, whatever the window
// lengths; order 0 and the first window hand on the window's starting loads;
// the "accepted_loads" base moves the extrapolation by the last accepted
// iterate's departure from the fluid's loads.
#include "cosim/coupler/extrapolation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace cosim;

namespace {

// Loads linear in time, different at each node: dp_i(t) = a_i + b_i t.
std::vector<double> linear_loads(double t) { return {1.0 + 2.0 * t, -3.0 + 0.5 * t, 10.0 - 40.0 * t}; }
// Loads quadratic in time: dp_i(t) = a_i + b_i t + c_i t^2.
std::vector<double> quadratic_loads(double t) {
  return {1.0 + 2.0 * t - 300.0 * t * t, -3.0 + 0.5 * t + 80.0 * t * t, 10.0 - 40.0 * t + 1e3 * t * t};
}

}  // namespace

TEST(Extrapolation, LinearOrderIsExactForLinearLoads) {
  LoadsExtrapolation e(1, false);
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
    e.window_closed(linear_loads(t), dt, {});
    t += dt;
  }
}

TEST(Extrapolation, LinearOrderOnAKnownHistory) {
  LoadsExtrapolation e(1, false);
  e.window_closed({2.0}, 0.1, {});  // dp = 2 at the start of a 0.1 s window
  // dp = 3 at the start of a 0.05 s window: 3 + (0.05 / 0.1) (3 - 2) = 3.5.
  EXPECT_DOUBLE_EQ(e.first_iterate({3.0}, 0.05)[0], 3.5);
}

TEST(Extrapolation, ZerothOrderHandsOnTheLastLoads) {
  LoadsExtrapolation e(0, false);
  e.window_closed(linear_loads(0.0), 0.01, {});
  std::vector<double> dp = linear_loads(0.01);
  EXPECT_EQ(e.first_iterate(dp, 0.01), dp);
}

TEST(Extrapolation, QuadraticOrderIsExactForQuadraticLoads) {
  LoadsExtrapolation e(2, false);
  const double dts[] = {0.01, 0.004, 0.025, 0.0125, 0.02};
  double t = 0.0;
  for (int k = 0; k < 5; ++k) {
    const double dt = dts[k];
    std::vector<double> x = e.first_iterate(quadratic_loads(t), dt), exact = quadratic_loads(t + dt);
    if (k >= 2) {  // with three window starts
      for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], exact[i], 1e-12 * (1 + std::abs(exact[i])));
    }
    e.window_closed(quadratic_loads(t), dt, {});
    t += dt;
  }
}

TEST(Extrapolation, QuadraticWeightsOfEqualWindows) {
  LoadsExtrapolation e(2, false);
  e.window_closed({1.0}, 0.1, {});
  e.window_closed({4.0}, 0.1, {});
  // 3 * 9 - 3 * 4 + 1 * 1 = 16: the squares 1, 4, 9 go on to 16.
  EXPECT_NEAR(e.first_iterate({9.0}, 0.1)[0], 16.0, 1e-12);
}

TEST(Extrapolation, AcceptedBaseStartsTheFluidsSlopeFromTheAcceptedIterate) {
  LoadsExtrapolation e(1, true);
  // Window 0 starts with dp = 2 (no history: the first iterate is dp) and accepts 2.9.
  EXPECT_EQ(e.first_iterate({2.0}, 0.1)[0], 2.0);
  e.window_closed({2.0}, 0.1, {2.9});
  // Window 1 starts with the fluid's dp = 3: 2.9 + (0.05 / 0.1) (3 - 2) = 3.4.
  EXPECT_DOUBLE_EQ(e.first_iterate({3.0}, 0.05)[0], 3.4);
  // The history survives a restart archive.
  StateArchive saved = StateArchive::for_saving();
  e.archive(saved);
  const std::string file = testing::TempDir() + "extrapolation_state.bin";
  saved.write(file);
  LoadsExtrapolation resumed(1, true);
  StateArchive loaded = StateArchive::load(file);
  resumed.archive(loaded);
  EXPECT_DOUBLE_EQ(resumed.first_iterate({3.0}, 0.05)[0], 3.4);
}

TEST(Extrapolation, AcceptedBaseOfOrderZeroIsTheAcceptedIterate) {
  LoadsExtrapolation e(0, true);
  e.window_closed({2.0}, 0.1, {2.9});
  EXPECT_EQ(e.first_iterate({3.0}, 0.1)[0], 2.9);
}
