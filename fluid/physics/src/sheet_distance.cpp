// The distance to a polyline sheet, see sheet_distance.hpp.
#include "cosim/physics/sheet_distance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cosim::physics {

SheetDistance::SheetDistance(const std::vector<double>& r, const std::vector<double>& y) {
  if (r.size() != y.size() || r.size() < 2)
    throw std::invalid_argument("SheetDistance: the sheet needs at least two nodes, as many r as y");
  const std::size_t n = r.size() - 1;
  ar_.resize(n), ay_.resize(n), dr_.resize(n), dy_.resize(n), inv_length2_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    ar_[k] = r[k], ay_[k] = y[k];
    dr_[k] = r[k + 1] - r[k], dy_[k] = y[k + 1] - y[k];
    const double l2 = dr_[k] * dr_[k] + dy_[k] * dy_[k];
    inv_length2_[k] = l2 > 0 ? 1.0 / l2 : 0.0;
  }
}

double SheetDistance::operator()(double r, double y) const {
  double d = 0;
  distances(&r, &y, 1, &d);
  return d;
}

void SheetDistance::distances(const double* r, const double* y, std::size_t n, double* d) const {
  // Segments outside, points inside: the point loop is element-wise (a
  // running minimum per point, no reduction), so it vectorises as it stands.
  std::fill(d, d + n, 1e300);
  for (std::size_t k = 0; k < ar_.size(); ++k) {
    const double ar = ar_[k], ay = ay_[k], dr = dr_[k], dy = dy_[k], w = inv_length2_[k];
    for (std::size_t p = 0; p < n; ++p) {
      const double pr = r[p] - ar, py = y[p] - ay;
      double t = (pr * dr + py * dy) * w;
      t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
      const double er = pr - t * dr, ey = py - t * dy, e2 = er * er + ey * ey;
      d[p] = e2 < d[p] ? e2 : d[p];
    }
  }
  for (std::size_t p = 0; p < n; ++p) d[p] = std::sqrt(d[p]);
}

}  // namespace cosim::physics
