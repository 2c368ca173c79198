// Initial meridian shapes; see initial_shape.hpp.
#include "cosim/structure/initial_shape.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cosim::structure {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Line nodes strictly between the skirt (xs, ys) and the payload (0, 0),
// equally spaced: the line's nl + 1 segments all at their constructed length.
void add_straight_lines(ChainShape& shape, double xs, double ys, int line_nodes) {
  for (int j = 1; j <= line_nodes; ++j) {
    const double f = static_cast<double>(j) / (line_nodes + 1);
    shape.x.push_back(xs * (1.0 - f));
    shape.y.push_back(ys * (1.0 - f));
  }
  shape.payload_y = 0.0;
}
}  // namespace

ChainShape cone_cap_shape(double radial_length, int canopy_nodes, double line_length, int line_nodes, double line_angle,
                          double cone_angle) {
  const double S = radial_length;
  const double skirt_r = line_length * std::sin(line_angle);
  const double skirt_y = line_length * std::cos(line_angle);
  // Cap polar extent beta = pi/2 + cone_angle (tangent to the cone). With the
  // cone length lc and cap radius rho: skirt_r + lc sin(theta) = rho cos(theta)
  // (the tangent point), lc + rho beta = S (the constructed arc length).
  const double beta = 0.5 * kPi + cone_angle;
  const double ct = std::cos(cone_angle), st = std::sin(cone_angle);
  const double denom = 1.0 + st * beta / ct;
  if (!(ct > 0.0) || !(denom > 0.0)) throw std::invalid_argument("cone angle must be within (-60, 80) degrees");
  const double lc = (S - skirt_r * beta / ct) / denom;
  if (lc < 0.0)
    throw std::invalid_argument("the canopy's arc length (" + std::to_string(S) +
                                " m) is too short for a cap tangent to this cone: reduce the line angle");
  const double rho = (skirt_r + lc * st) / ct;
  const double tx = skirt_r + lc * st, ty = skirt_y + lc * ct;  // cap-cone tangent point
  const double centre_y = ty + rho * st;
  const double cap_length = rho * beta;

  ChainShape shape;
  const double h = S / (canopy_nodes - 1);
  for (int i = 0; i < canopy_nodes; ++i) {
    const double s = (i == canopy_nodes - 1) ? S : i * h;
    if (s <= cap_length) {
      const double a = s / rho;
      shape.x.push_back(rho * std::sin(a));
      shape.y.push_back(centre_y + rho * std::cos(a));
    } else {
      const double d = s - cap_length;  // down the cone from the tangent point
      shape.x.push_back(tx - d * st);
      shape.y.push_back(ty - d * ct);
    }
  }
  shape.x.front() = 0.0;
  shape.x.back() = skirt_r;
  shape.y.back() = skirt_y;
  add_straight_lines(shape, skirt_r, skirt_y, line_nodes);
  return shape;
}

ChainShape hanging_shape(double radial_length, int canopy_nodes, double line_length, int line_nodes,
                         double canopy_angle) {
  const double skirt_r = radial_length * std::sin(canopy_angle);
  if (skirt_r > line_length)
    throw std::invalid_argument("the lines are shorter than the skirt radius of this hanging shape");
  const double skirt_y = std::sqrt(line_length * line_length - skirt_r * skirt_r);
  const double apex_y = skirt_y + radial_length * std::cos(canopy_angle);
  ChainShape shape;
  for (int i = 0; i < canopy_nodes; ++i) {
    const double f = static_cast<double>(i) / (canopy_nodes - 1);
    shape.x.push_back(f * skirt_r);
    shape.y.push_back(apex_y + f * (skirt_y - apex_y));
  }
  add_straight_lines(shape, skirt_r, skirt_y, line_nodes);
  return shape;
}

ChainShape initial_shape(const MsdParameters& p) {
  const auto& s = p.initial_shape;
  if (s.kind == InitialShapeSpec::Kind::hanging)
    return hanging_shape(p.canopy_radial_length(), p.canopy_nodes, p.line_length, p.line_nodes, s.canopy_angle);
  return cone_cap_shape(p.canopy_radial_length(), p.canopy_nodes, p.line_length, p.line_nodes, s.line_angle,
                        s.cone_angle);
}

}  // namespace cosim::structure
