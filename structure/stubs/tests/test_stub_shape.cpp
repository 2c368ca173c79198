// The rigid-canopy stub's pressure force: uniform dp on any canopy gives
// dp * pi * R_skirt^2; a linear dp in r is integrated exactly.
#include "stub_shape.hpp"

#include <gtest/gtest.h>

#include <cmath>

TEST(StubShape, UniformPressureForceIsProjectedArea) {
  for (double angle : {0.0, 0.7, 1.5, 2.2}) {
    cosim::Meridian m = cosim::spherical_cap(2.0, angle, 13);
    std::vector<double> dp(m.size(), 37.0);
    EXPECT_NEAR(cosim::stubs::axial_pressure_force(m.r, dp), 37.0 * M_PI * m.r.back() * m.r.back(), 1e-10);
  }
}

TEST(StubShape, LinearPressureIntegratedExactly) {
  // dp = r on a flat disk: F = integral_0^R r 2 pi r dr = 2 pi R^3 / 3.
  cosim::Meridian m = cosim::spherical_cap(1.5, 0.0, 7);
  EXPECT_NEAR(cosim::stubs::axial_pressure_force(m.r, m.r), 2 * M_PI * std::pow(1.5, 3) / 3, 1e-12);
}

TEST(StubShape, ParsesShapesAndNamesBadKeys) {
  auto c = cosim::Config::from_json(
      nlohmann::json::parse(R"({"shape": {"type": "points", "x_m": [0.1, 1], "y_m": [0, 0]}})"));
  try {
    cosim::stubs::parse_shape(c.section("shape"));
    FAIL();
  } catch (const cosim::ConfigError& e) {
    EXPECT_EQ(e.path(), "shape.x_m");
  }
}
