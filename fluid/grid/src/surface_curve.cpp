#include "cosim/grid/surface_curve.hpp"

#include "cosim/common/mapping.hpp"
#include "cosim/grid/clustering.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cosim::grid {

SurfaceLayout make_layout(const GridSettings& s) {
  SurfaceLayout L;
  L.body = s.body;
  L.ni = s.cells_around;
  if (s.body == BodyKind::ThinShell) {
    if ((s.cells_around - s.skirt_cells) % 2 != 0 || s.skirt_cells < 2)
      throw std::invalid_argument("grid layout: cells_around - skirt_cells must be even and skirt_cells >= 2");
    const int m = (s.cells_around - s.skirt_cells) / 2;
    L.surface_cells = m;
    L.sigma = two_sided_stretching(m, s.apex_spacing_ratio / m, s.skirt_spacing_ratio / m);
  } else {
    const int m = s.cells_around;
    L.surface_cells = m;
    L.sigma = two_sided_stretching(m, s.pole_spacing_ratio / m, s.pole_spacing_ratio / m);
  }
  return L;
}

Meridian resample_body(const Meridian& curve, const SurfaceLayout& L, int degree) {
  if (curve.size() < 2 || curve.r.size() != curve.y.size())
    throw std::invalid_argument("grid surface: the body curve needs at least two nodes with r and y each");
  const std::vector<double> s = arc_length(curve.r, curve.y);
  const double length = s.back();
  const double tol = 1e-3 * length;
  if (std::abs(curve.r.front()) > tol)
    throw std::invalid_argument(
        "grid surface: the first node (apex) is not on the axis: r = " + std::to_string(curve.r.front()) + " m");
  if (L.body == BodyKind::Solid && std::abs(curve.r.back()) > tol)
    throw std::invalid_argument(
        "grid surface: a solid body's last node is not on the axis: r = " + std::to_string(curve.r.back()) + " m");
  Meridian out;
  resample_curve(curve.r, curve.y, L.sigma, std::min<int>(degree, static_cast<int>(curve.size()) - 1), out.r, out.y);
  out.r.front() = 0.0;
  if (L.body == BodyKind::Solid) out.r.back() = 0.0;
  return out;
}

void midline_tangents(const Meridian& p, std::vector<double>& tr, std::vector<double>& ty) {
  const std::size_t n = p.size();
  tr.assign(n, 0.0);
  ty.assign(n, 0.0);
  auto unit = [&](std::size_t k, double a, double b) {
    double len = std::hypot(a, b);
    if (!(len > 0)) throw std::invalid_argument("grid surface: coincident midline nodes at " + std::to_string(k));
    tr[k] = a / len;
    ty[k] = b / len;
  };
  std::vector<double> s = arc_length(p.r, p.y);
  unit(0, 1.0, 0.0);  // mirror symmetry at the apex: the tangent is radial
  for (std::size_t k = 1; k + 1 < n; ++k) {
    // Second-order first derivative on unequal intervals h1, h2.
    const double h1 = s[k] - s[k - 1], h2 = s[k + 1] - s[k];
    const double wm = -h2 / (h1 * (h1 + h2)), w0 = (h2 - h1) / (h1 * h2), wp = h1 / (h2 * (h1 + h2));
    unit(k, wm * p.r[k - 1] + w0 * p.r[k] + wp * p.r[k + 1], wm * p.y[k - 1] + w0 * p.y[k] + wp * p.y[k + 1]);
  }
  if (n >= 3) {
    const std::size_t k = n - 1;
    const double h1 = s[k - 1] - s[k - 2], h2 = s[k] - s[k - 1];
    const double w0 = (2 * h2 + h1) / (h2 * (h1 + h2)), wm = -(h1 + h2) / (h1 * h2), wmm = h2 / (h1 * (h1 + h2));
    unit(k, w0 * p.r[k] + wm * p.r[k - 1] + wmm * p.r[k - 2], w0 * p.y[k] + wm * p.y[k - 1] + wmm * p.y[k - 2]);
  } else {
    unit(n - 1, p.r[1] - p.r[0], p.y[1] - p.y[0]);
  }
}

void wall_points(const Meridian& mid, const SurfaceLayout& L, double thickness, std::vector<double>& r,
                 std::vector<double>& y) {
  r.assign(L.ni + 1, 0.0);
  y.assign(L.ni + 1, 0.0);
  if (L.body == BodyKind::Solid) {
    if (static_cast<int>(mid.size()) != L.ni + 1) throw std::invalid_argument("grid surface: wrong node count");
    r = mid.r;
    y = mid.y;
    return;
  }
  const int m = L.surface_cells;
  if (static_cast<int>(mid.size()) != m + 1) throw std::invalid_argument("grid surface: wrong midline node count");
  std::vector<double> tr, ty;
  midline_tangents(mid, tr, ty);
  const double h = 0.5 * thickness;
  for (int k = 0; k <= m; ++k) {
    // Upper normal: the tangent turned +90 degrees, (-t_y, t_x).
    const double nr = -ty[k], ny = tr[k];
    r[L.upper_node(k)] = mid.r[k] + h * nr;
    y[L.upper_node(k)] = mid.y[k] + h * ny;
    r[L.lower_node(k)] = mid.r[k] - h * nr;
    y[L.lower_node(k)] = mid.y[k] - h * ny;
  }
  r[0] = r[L.ni] = 0.0;
  // Skirt edge: a semicircle of radius t/2 about the last midline node, from
  // the upper normal through the tangent to the lower normal.
  const int ns = L.ni - 2 * m;
  const double nr = -ty[m], ny = tr[m];
  for (int c = 1; c < ns; ++c) {
    const double a = M_PI * c / ns;
    r[m + c] = mid.r[m] + h * (nr * std::cos(a) + tr[m] * std::sin(a));
    y[m + c] = mid.y[m] + h * (ny * std::cos(a) + ty[m] * std::sin(a));
  }
}

}  // namespace cosim::grid
