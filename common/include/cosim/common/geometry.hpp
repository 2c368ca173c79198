// Meridian curves in the (r, y) half-plane: arc length along an ordered
// polyline and the analytic shapes the stubs and the grid tests use.
// A meridian runs from the apex (on the axis, r = 0) outward to the skirt; for
// a solid body it runs from the axis above the body to the axis below it.
#pragma once

#include <vector>

namespace cosim {

struct Meridian {
  std::vector<double> r, y;  // [m]
  std::size_t size() const { return r.size(); }
};

// Cumulative arc length s_0 = 0, s_i = s_{i-1} + |p_i - p_{i-1}| [m].
std::vector<double> arc_length(const std::vector<double>& r, const std::vector<double>& y);

// A circular arc of arc length `length` starting at the apex (0, apex_y) with
// horizontal tangent and turning downward through `half_angle` [rad] (0 gives a
// flat disk of radius `length`); `nodes` points equally spaced in arc length.
Meridian spherical_cap(double length, double half_angle, int nodes, double apex_y = 0.0);

// d/d(half_angle) of spherical_cap's node positions at fixed length: with
// half_angle(t) this gives the node velocities of an inflating cap.
Meridian spherical_cap_rate(double length, double half_angle, int nodes);

// A sphere's meridian from the top pole (0, centre_y + radius) to the bottom
// pole, `nodes` points equally spaced in polar angle.
Meridian sphere_meridian(double radius, int nodes, double centre_y = 0.0);

}  // namespace cosim
