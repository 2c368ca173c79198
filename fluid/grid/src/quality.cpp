#include "cosim/grid/quality.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cosim::grid {
namespace {

// The Jacobian at corner k of a cell: the cross product of its two edges.
double corner_cross(const double x[4], const double y[4], int k) {
  const int n = (k + 1) % 4, p = (k + 3) % 4;
  return (x[n] - x[k]) * (y[p] - y[k]) - (y[n] - y[k]) * (x[p] - x[k]);
}

}  // namespace

QualityReport assess_quality(const StructuredGrid& g, const SurfaceLayout& layout, double d) {
  QualityReport q;
  q.min_jacobian = INFINITY;
  q.min_scaled_jacobian = INFINITY;
  const double deg = 180.0 / M_PI;
  for (int i = 0; i < g.ni; ++i) {
    for (int j = 0; j < g.nj; ++j) {
      const double x[4] = {g.X(i, j), g.X(i + 1, j), g.X(i + 1, j + 1), g.X(i, j + 1)};
      const double y[4] = {g.Y(i, j), g.Y(i + 1, j), g.Y(i + 1, j + 1), g.Y(i, j + 1)};
      double jmin = INFINITY, smin = INFINITY, amax = -INFINITY, amin = INFINITY, lmax = 0.0, lmin = INFINITY;
      for (int k = 0; k < 4; ++k) {
        const int n = (k + 1) % 4, p = (k + 3) % 4;
        const double e1x = x[n] - x[k], e1y = y[n] - y[k], e2x = x[p] - x[k], e2y = y[p] - y[k];
        const double cross = corner_cross(x, y, k), dot = e1x * e2x + e1y * e2y;
        const double l1 = std::hypot(e1x, e1y), l2 = std::hypot(e2x, e2y);
        jmin = std::min(jmin, cross);
        smin = std::min(smin, l1 > 0 && l2 > 0 ? cross / (l1 * l2) : -1.0);
        const double angle = std::atan2(cross, dot) * deg;  // in (-180, 180]; negative when folded
        amax = std::max(amax, angle);
        amin = std::min(amin, angle);
        lmax = std::max(lmax, l1);
        lmin = std::min(lmin, l1);
      }
      if (jmin < q.min_jacobian) q.min_jacobian = jmin, q.min_jacobian_cell = {i, j};
      q.min_scaled_jacobian = std::min(q.min_scaled_jacobian, smin);
      if (!(jmin > 0)) {
        if (q.folded_cells == 0) q.first_folded_cell = {i, j};
        ++q.folded_cells;
      }
      const double skew = std::max((amax - 90.0) / 90.0, (90.0 - amin) / 90.0);
      if (skew > q.max_skewness) q.max_skewness = skew, q.max_skewness_cell = {i, j};
      const double aspect = lmin > 0 ? lmax / lmin : INFINITY;
      if (aspect > q.max_aspect_ratio) q.max_aspect_ratio = aspect, q.max_aspect_cell = {i, j};
    }
  }
  // Wall: the first eta line against the wall tangent (mirror tangent on the axis).
  for (int i = 0; i <= g.ni; ++i) {
    double tx, ty;
    if (i == 0) {
      tx = 1.0, ty = 0.0;
    } else if (i == g.ni) {
      tx = -1.0, ty = 0.0;
    } else {
      tx = g.X(i + 1, 0) - g.X(i - 1, 0), ty = g.Y(i + 1, 0) - g.Y(i - 1, 0);
      const double l = std::hypot(tx, ty);
      tx /= l, ty /= l;
    }
    const double ex = g.X(i, 1) - g.X(i, 0), ey = g.Y(i, 1) - g.Y(i, 0);
    const double h = -ex * ty + ey * tx, s = ex * tx + ey * ty;
    const double deviation = std::abs(std::atan2(s, h)) * deg;  // 0 when orthogonal
    q.worst_first_cell_error = std::max(q.worst_first_cell_error, std::abs(h - d) / d);
    if (layout.near_skirt_edge(i)) {
      q.worst_skirt_angle_deg = std::max(q.worst_skirt_angle_deg, deviation);
    } else if (deviation >= q.worst_wall_angle_deg) {
      q.worst_wall_angle_deg = deviation, q.worst_wall_node = i;
    }
  }
  return q;
}

QualityReport find_folded_cells(const StructuredGrid& g) {
  QualityReport q;
  for (int i = 0; i < g.ni; ++i)
    for (int j = 0; j < g.nj; ++j) {
      const double x[4] = {g.X(i, j), g.X(i + 1, j), g.X(i + 1, j + 1), g.X(i, j + 1)};
      const double y[4] = {g.Y(i, j), g.Y(i + 1, j), g.Y(i + 1, j + 1), g.Y(i, j + 1)};
      bool folded = false;
      for (int k = 0; k < 4; ++k) folded = folded || !(corner_cross(x, y, k) > 0);
      if (!folded) continue;
      if (q.folded_cells == 0) q.first_folded_cell = {i, j};
      ++q.folded_cells;
    }
  return q;
}

std::string format_quality(const QualityReport& q) {
  char line[512];
  std::snprintf(line, sizeof line,
                "minJ %.3e m2 at (%d,%d)  minSJ %.3f  wall %.2f deg at i=%d  skirt %.2f deg  "
                "first-cell err %.2f%%  skew %.3f at (%d,%d)  aspect %.1f at (%d,%d)  folded %d",
                q.min_jacobian, q.min_jacobian_cell.i, q.min_jacobian_cell.j, q.min_scaled_jacobian,
                q.worst_wall_angle_deg, q.worst_wall_node, q.worst_skirt_angle_deg, 100.0 * q.worst_first_cell_error,
                q.max_skewness, q.max_skewness_cell.i, q.max_skewness_cell.j, q.max_aspect_ratio, q.max_aspect_cell.i,
                q.max_aspect_cell.j, q.folded_cells);
  return line;
}

}  // namespace cosim::grid
