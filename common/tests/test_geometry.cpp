// Analytic meridians: arc length and rates against closed forms.
#include "cosim/common/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

TEST(Geometry, CapKeepsItsArcLengthAndSkirtRadius) {
  const double L = 2.1336, angle = M_PI / 3;
  cosim::Meridian m = cosim::spherical_cap(L, angle, 401);
  auto s = cosim::arc_length(m.r, m.y);
  EXPECT_NEAR(s.back(), L, 1e-5 * L);  // chords of a circle fall short by O(h^2)
  EXPECT_NEAR(m.r.back(), L * std::sin(angle) / angle, 1e-12);
  EXPECT_DOUBLE_EQ(m.r.front(), 0.0);
  cosim::Meridian flat = cosim::spherical_cap(L, 0.0, 5);
  EXPECT_DOUBLE_EQ(flat.r.back(), L);
  EXPECT_DOUBLE_EQ(flat.y.back(), 0.0);
}

TEST(Geometry, CapRateIsTheDerivativeInHalfAngle) {
  const double L = 2.0, h = 1e-6;
  for (double angle : {1e-7, 0.3, 1.2, 2.5}) {
    cosim::Meridian d = cosim::spherical_cap_rate(L, angle, 9);
    cosim::Meridian p = cosim::spherical_cap(L, angle + h, 9), q = cosim::spherical_cap(L, std::max(angle - h, 0.0), 9);
    double width = angle + h - std::max(angle - h, 0.0);
    for (int i = 0; i < 9; ++i) {
      EXPECT_NEAR(d.r[i], (p.r[i] - q.r[i]) / width, 1e-6) << "angle " << angle << " node " << i;
      EXPECT_NEAR(d.y[i], (p.y[i] - q.y[i]) / width, 1e-6) << "angle " << angle << " node " << i;
    }
  }
}

TEST(Geometry, SphereMeridianRunsPoleToPole) {
  cosim::Meridian m = cosim::sphere_meridian(0.5, 33, 1.0);
  EXPECT_DOUBLE_EQ(m.y.front(), 1.5);
  EXPECT_DOUBLE_EQ(m.y.back(), 0.5);
  EXPECT_DOUBLE_EQ(m.r.back(), 0.0);
  EXPECT_NEAR(m.r[16], 0.5, 1e-15);
}
