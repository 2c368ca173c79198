#include "cosim/common/geometry.hpp"

#include <cmath>
#include <stdexcept>

namespace cosim {

std::vector<double> arc_length(const std::vector<double>& r, const std::vector<double>& y) {
  if (r.size() != y.size()) throw std::invalid_argument("arc_length: r and y differ in size");
  std::vector<double> s(r.size(), 0.0);
  for (std::size_t i = 1; i < r.size(); ++i) s[i] = s[i - 1] + std::hypot(r[i] - r[i - 1], y[i] - y[i - 1]);
  return s;
}

// Node at arc length s on an arc of curvature k = half_angle / length:
//   r = sin(k s) / k,  y = apex_y - (1 - cos(k s)) / k = apex_y - 2 sin^2(k s / 2) / k,
// the last form free of cancellation as k -> 0.
Meridian spherical_cap(double length, double half_angle, int nodes, double apex_y) {
  if (nodes < 2 || length <= 0) throw std::invalid_argument("spherical_cap: needs length > 0 and nodes >= 2");
  Meridian m;
  double k = half_angle / length;
  for (int i = 0; i < nodes; ++i) {
    double s = length * i / (nodes - 1), a = k * s;
    if (k == 0.0) {
      m.r.push_back(s);
      m.y.push_back(apex_y);
    } else {
      double half = std::sin(0.5 * a);
      m.r.push_back(std::sin(a) / k);
      m.y.push_back(apex_y - 2.0 * half * half / k);
    }
  }
  return m;
}

// d/dtheta at fixed s, with k = theta / L, a = k s, dk/dtheta = 1/L:
//   dr/dtheta = (a cos a - sin a) / (k^2 L),  dy/dtheta = -(a sin a - (1 - cos a)) / (k^2 L);
// below a = 0.01 the numerators' series -a^3/3 + a^5/30 and a^2/2 - a^4/8 avoid cancellation.
Meridian spherical_cap_rate(double length, double half_angle, int nodes) {
  Meridian m;
  double k = half_angle / length;
  for (int i = 0; i < nodes; ++i) {
    double s = length * i / (nodes - 1), a = k * s;
    if (std::abs(a) < 1e-2) {
      m.r.push_back(-k * s * s * s * (1.0 / 3.0 - a * a / 30.0) / length);
      m.y.push_back(-s * s * (0.5 - a * a / 8.0) / length);
    } else {
      m.r.push_back((a * std::cos(a) - std::sin(a)) / (k * k * length));
      m.y.push_back(-(a * std::sin(a) - (1.0 - std::cos(a))) / (k * k * length));
    }
  }
  return m;
}

Meridian sphere_meridian(double radius, int nodes, double centre_y) {
  if (nodes < 3 || radius <= 0) throw std::invalid_argument("sphere_meridian: needs radius > 0 and nodes >= 3");
  Meridian m;
  for (int i = 0; i < nodes; ++i) {
    double theta = M_PI * i / (nodes - 1);
    m.r.push_back(i == 0 || i == nodes - 1 ? 0.0 : radius * std::sin(theta));
    m.y.push_back(centre_y + radius * std::cos(theta));
  }
  return m;
}

}  // namespace cosim
