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
  const std::size_t m = ar_.size();
  for (std::size_t p = 0; p < n; ++p) {
    // Four lanes of the minimum, so that the segment loop vectorises without
    // reassociating a single chain of comparisons.
    double lane[4] = {1e300, 1e300, 1e300, 1e300};
    std::size_t k = 0;
    for (; k + 4 <= m; k += 4)
      for (int l = 0; l < 4; ++l) {
        const std::size_t s = k + l;
        const double pr = r[p] - ar_[s], py = y[p] - ay_[s];
        const double t = std::clamp((pr * dr_[s] + py * dy_[s]) * inv_length2_[s], 0.0, 1.0);
        const double er = pr - t * dr_[s], ey = py - t * dy_[s];
        lane[l] = std::min(lane[l], er * er + ey * ey);
      }
    for (; k < m; ++k) {
      const double pr = r[p] - ar_[k], py = y[p] - ay_[k];
      const double t = std::clamp((pr * dr_[k] + py * dy_[k]) * inv_length2_[k], 0.0, 1.0);
      const double er = pr - t * dr_[k], ey = py - t * dy_[k];
      lane[0] = std::min(lane[0], er * er + ey * ey);
    }
    d[p] = std::sqrt(std::min(std::min(lane[0], lane[1]), std::min(lane[2], lane[3])));
  }
}

}  // namespace cosim::physics
