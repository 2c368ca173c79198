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

namespace {

constexpr std::size_t kBlock = 8;  // points, and segments, taken together

struct Box {
  double r0 = 1e300, r1 = -1e300, y0 = 1e300, y1 = -1e300;
  void add(double r, double y) {
    r0 = std::min(r0, r), r1 = std::max(r1, r), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
};

// The smallest squared distance between two boxes (0 when they overlap).
double gap2(const Box& a, const Box& b) {
  const double dr = std::max({0.0, a.r0 - b.r1, b.r0 - a.r1}), dy = std::max({0.0, a.y0 - b.y1, b.y0 - a.y1});
  return dr * dr + dy * dy;
}

}  // namespace

void SheetDistance::distances(const double* r, const double* y, std::size_t n, double* d) const {
  // Points and segments in blocks of eight. For each block of points the
  // blocks of segments are taken nearest box first, and a segment block whose
  // box lies farther than every point's nearest so far cannot hold a nearer
  // point: the result is the exact minimum over all segments.
  const std::size_t m = ar_.size(), segment_blocks = (m + kBlock - 1) / kBlock;
  std::vector<Box> segment_box(segment_blocks);
  for (std::size_t k = 0; k < m; ++k) {
    segment_box[k / kBlock].add(ar_[k], ay_[k]);
    segment_box[k / kBlock].add(ar_[k] + dr_[k], ay_[k] + dy_[k]);
  }
  std::vector<std::pair<double, std::size_t>> order(segment_blocks);
  for (std::size_t p0 = 0; p0 < n; p0 += kBlock) {
    const std::size_t p1 = std::min(n, p0 + kBlock);
    Box points;
    for (std::size_t p = p0; p < p1; ++p) points.add(r[p], y[p]), d[p] = 1e300;
    for (std::size_t b = 0; b < segment_blocks; ++b) order[b] = {gap2(points, segment_box[b]), b};
    std::sort(order.begin(), order.end());
    for (const auto& [gap, b] : order) {
      double worst = 0.0;
      for (std::size_t p = p0; p < p1; ++p) worst = std::max(worst, d[p]);
      if (gap > worst) break;
      const std::size_t k1 = std::min(m, (b + 1) * kBlock);
      for (std::size_t k = b * kBlock; k < k1; ++k) {
        const double ar = ar_[k], ay = ay_[k], dr = dr_[k], dy = dy_[k], w = inv_length2_[k];
        for (std::size_t p = p0; p < p1; ++p) {
          const double pr = r[p] - ar, py = y[p] - ay;
          double t = (pr * dr + py * dy) * w;
          t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
          const double er = pr - t * dr, ey = py - t * dy, e2 = er * er + ey * ey;
          d[p] = e2 < d[p] ? e2 : d[p];
        }
      }
    }
  }
  for (std::size_t p = 0; p < n; ++p) d[p] = std::sqrt(d[p]);
}

}  // namespace cosim::physics
