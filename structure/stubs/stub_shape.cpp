#include "stub_shape.hpp"

#include <cmath>

namespace cosim::stubs {

Meridian parse_shape(const Config& shape) {
  std::string type = shape.string("type", {"cap", "sphere", "points"});
  if (type == "cap")
    return spherical_cap(shape.real("length_m", Bounds::positive()),
                         shape.real_or("half_angle_deg", 0.0, Bounds::closed(0, 180)) * M_PI / 180.0,
                         static_cast<int>(shape.integer("nodes", 2, 100000)), shape.real_or("apex_y_m", 0.0));
  if (type == "sphere")
    return sphere_meridian(shape.real("radius_m", Bounds::positive()),
                           static_cast<int>(shape.integer("nodes", 3, 100000)), shape.real_or("centre_y_m", 0.0));
  Meridian m{shape.reals("x_m", Bounds::non_negative(), 2), shape.reals("y_m", {}, 2)};
  if (m.r.size() != m.y.size())
    throw shape.error("y_m", "has " + std::to_string(m.y.size()) + " values, x_m has " + std::to_string(m.r.size()));
  if (m.r.front() != 0.0) throw shape.error("x_m", "the first node (the apex) must be on the axis, x = 0");
  return m;
}

double axial_pressure_force(const std::vector<double>& r, const std::vector<double>& dp) {
  double force = 0.0;
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    double dr = r[i + 1] - r[i];
    force += 2.0 * M_PI * dr * (dp[i] * (r[i] / 3.0 + r[i + 1] / 6.0) + dp[i + 1] * (r[i] / 6.0 + r[i + 1] / 3.0));
  }
  return force;
}

}  // namespace cosim::stubs
