#include "cosim/grid/clustering.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cosim::grid;

TEST(TwoSidedStretching, EndSpacingsAndMonotone) {
  for (auto [first, last] : {std::pair{0.005, 0.002}, {0.01, 0.04}, {0.02, 0.02}, {0.05, 0.05}}) {
    const int n = 60;
    auto s = two_sided_stretching(n, first, last);
    ASSERT_EQ(s.size(), n + 1u);
    EXPECT_EQ(s.front(), 0.0);
    EXPECT_EQ(s.back(), 1.0);
    for (int k = 0; k < n; ++k) ASSERT_GT(s[k + 1], s[k]);
    // The continuous map has the exact end slopes; the discrete end intervals
    // differ by the second derivative, O(1/n).
    EXPECT_NEAR((s[1] - s[0]) / first, 1.0, 0.1) << first << " " << last;
    EXPECT_NEAR((s[n] - s[n - 1]) / last, 1.0, 0.1) << first << " " << last;
  }
}

TEST(TwoSidedStretching, UniformWhenBothEndsAreTheMean) {
  auto s = two_sided_stretching(10, 0.1, 0.1);
  for (int k = 0; k <= 10; ++k) EXPECT_NEAR(s[k], 0.1 * k, 1e-12);
}

TEST(GeometricRatio, SumsToTheLength) {
  for (double length : {0.5, 6.0, 30.0}) {
    const double r = geometric_ratio(0.01, length, 60);
    double sum = 0.0, ds = 0.01;
    for (int k = 0; k < 60; ++k) sum += ds, ds *= r;
    EXPECT_NEAR(sum, length, 1e-9 * length);
  }
}

TEST(GeometricRatio, NewtonFromAnyStartReachesRounding) {
  // The eta lines' stretching is solved at every grid update from the last
  // root: cold and warm starts must both give the ratio to rounding.
  for (double length : {0.59, 0.6, 0.61, 6.0, 30.0}) {
    const double cold = log_geometric_ratio(0.01, length, 60, NAN);
    for (double guess : {cold, cold * (1 + 1e-6), cold * (1 - 1e-3), cold * 1.5, 0.5 * cold}) {
      const double lr = log_geometric_ratio(0.01, length, 60, guess);
      // sum_k r^k = expm1(60 lr) / expm1(lr), exact in long double to well below 1e-15.
      const long double sum = lr == 0.0 ? 60.0L : std::expm1(60.0L * lr) / std::expm1(static_cast<long double>(lr));
      EXPECT_NEAR(static_cast<double>(sum * 0.01L / length), 1.0, 4e-15) << length << " from " << guess;
      EXPECT_NEAR(lr, cold, 1e-14 * std::max(1.0, std::abs(cold))) << length << " from " << guess;
    }
  }
}
