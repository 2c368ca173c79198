// Canopy midlines for the grid tests: a spherical cap continued by a cone
// (the structure's initial shape family, DESIGN section 5) with an optional
// apex dimple (wake recontact). Same construction as
// scripts/make_c9_inflation_shapes.py.
#pragma once

#include "cosim/common/geometry.hpp"

#include <cmath>

namespace cosim::grid::shapes {

// Arc length `length` from the apex at (0, apex_y): a circular arc of length
// cap_length turning through cap_angle, then a straight cone along the arc's
// end tangent. `dip` lowers the apex region by dip * exp(-(s / dip_width)^2).
inline Meridian cap_cone(double length, double cap_length, double cap_angle, int nodes, double apex_y = 0.0,
                         double dip = 0.0, double dip_width = 0.3) {
  Meridian m;
  const double k = cap_angle / cap_length;
  for (int n = 0; n < nodes; ++n) {
    const double s = length * n / (nodes - 1);
    double r, y;
    const double sc = std::min(s, cap_length);
    if (std::abs(k * sc) < 1e-9) {
      r = sc, y = 0.0;
    } else {
      r = std::sin(k * sc) / k, y = -(1.0 - std::cos(k * sc)) / k;
    }
    if (s > cap_length) {
      r += (s - cap_length) * std::cos(cap_angle);
      y -= (s - cap_length) * std::sin(cap_angle);
    }
    y -= dip * std::exp(-(s / dip_width) * (s / dip_width));
    m.r.push_back(n == 0 ? 0.0 : r);
    m.y.push_back(apex_y + y);
  }
  return m;
}

constexpr double kC9Meridian = 2.134;  // half-scale C-9: constructed diameter 14 ft / 2 [m]

}  // namespace cosim::grid::shapes
