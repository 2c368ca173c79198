// Surface pressures, dp at the structure nodes and wall velocities, see surface_loads.hpp.
#include "cosim/flow/surface_loads.hpp"

#include "cosim/common/mapping.hpp"

#include <algorithm>
#include <cmath>

namespace cosim::flow {

namespace {
// Normalised arc length of the structure nodes, degree limited by their count.
LagrangeMap map_between(const std::vector<double>& from, const std::vector<double>& to, int degree) {
  int d = std::min<int>(degree, static_cast<int>(from.size()) - 1);
  return LagrangeMap(from, to, d);
}
}  // namespace

SurfacePressure surface_pressure(const std::vector<double>& fp, const grid::SurfaceLayout& L) {
  const int ni = L.ni;
  std::vector<double> pv(ni + 1);
  pv[0] = fp[0], pv[ni] = fp[ni - 1];
  for (int i = 1; i < ni; ++i) pv[i] = 0.5 * (fp[i - 1] + fp[i]);
  SurfacePressure sp;
  const int m = L.surface_cells;
  sp.upper.resize(m + 1), sp.lower.assign(m + 1, 0.0);
  for (int k = 0; k <= m; ++k) {
    sp.upper[k] = pv[L.upper_node(k)];
    if (L.body == grid::BodyKind::ThinShell) sp.lower[k] = pv[L.lower_node(k)];
  }
  return sp;
}

NodeLoads node_loads(const SurfacePressure& sp, const grid::SurfaceLayout& L, const Meridian& s, int degree) {
  LagrangeMap map = map_between(L.sigma, normalized_arc_length(s.r, s.y), degree);
  NodeLoads out;
  out.upper = map.apply(sp.upper);
  out.lower = map.apply(sp.lower);
  out.dp.resize(out.upper.size());
  const bool shell = L.body == grid::BodyKind::ThinShell;
  for (std::size_t k = 0; k < out.dp.size(); ++k) out.dp[k] = shell ? out.lower[k] - out.upper[k] : -out.upper[k];
  return out;
}

namespace {
// Area of the CFD surface belonging to each surface point (half of each
// adjacent midline segment): conical frusta pi (r_a + r_b) |ab| about the axis,
// or plain lengths per unit depth.
std::vector<double> surface_point_areas(const std::vector<double>& r, const std::vector<double>& y, bool axisymmetric) {
  const std::size_t n = r.size();
  std::vector<double> area(n, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double half = 0.5 * std::hypot(r[k + 1] - r[k], y[k + 1] - y[k]);
    const double r_mid = 0.5 * (r[k] + r[k + 1]);
    area[k] += axisymmetric ? M_PI * (r[k] + r_mid) * half : half;
    area[k + 1] += axisymmetric ? M_PI * (r[k + 1] + r_mid) * half : half;
  }
  return area;
}
}  // namespace

NodeLoads conservative_node_loads(const SurfacePressure& sp, const grid::SurfaceLayout& L, const Meridian& s,
                                  int kinematic_degree, bool axisymmetric) {
  // The kinematic map, as wall_face_velocity and the grid's resample_body build it.
  LagrangeMap kinematic = map_between(normalized_arc_length(s.r, s.y), L.sigma, kinematic_degree);
  std::vector<double> r, y;
  resample_curve(s.r, s.y, L.sigma, std::min<int>(kinematic_degree, static_cast<int>(s.r.size()) - 1), r, y);
  const std::vector<double> area = surface_point_areas(r, y, axisymmetric);
  const std::size_t m = area.size();
  std::vector<double> upper_force(m), lower_force(m);
  for (std::size_t k = 0; k < m; ++k) upper_force[k] = sp.upper[k] * area[k], lower_force[k] = sp.lower[k] * area[k];
  const std::vector<double> node_area = kinematic.apply_transpose(area);
  const std::vector<double> node_upper = kinematic.apply_transpose(upper_force);
  const std::vector<double> node_lower = kinematic.apply_transpose(lower_force);
  // A node that no CFD surface point sees (coarser CFD surface than structure)
  // keeps the interpolated value: the fluid cannot resolve it either way.
  const NodeLoads interpolated = node_loads(sp, L, s, kinematic_degree);
  double total_area = 0.0;
  for (double a : area) total_area += a;
  NodeLoads out = interpolated;
  const bool shell = L.body == grid::BodyKind::ThinShell;
  for (std::size_t i = 0; i < out.dp.size(); ++i) {
    if (!(node_area[i] > 1e-9 * total_area)) continue;
    out.upper[i] = node_upper[i] / node_area[i];
    out.lower[i] = node_lower[i] / node_area[i];
    out.dp[i] = shell ? out.lower[i] - out.upper[i] : -out.upper[i];
  }
  return out;
}

void wall_face_velocity(const Meridian& s, const std::vector<double>& u, const std::vector<double>& v,
                        const grid::SurfaceLayout& L, int degree, std::vector<double>& fu, std::vector<double>& fv) {
  LagrangeMap map = map_between(normalized_arc_length(s.r, s.y), L.sigma, degree);
  std::vector<double> nu = map.apply(u), nv = map.apply(v);
  const int ni = L.ni, m = L.surface_cells;
  std::vector<double> vu(ni + 1), vv(ni + 1);
  for (int i = 0; i <= ni; ++i) {
    int k = i;  // solid body, or the upper surface
    if (L.body == grid::BodyKind::ThinShell) k = i <= m ? i : (i >= ni - m ? ni - i : m);
    vu[i] = nu[k], vv[i] = nv[k];
  }
  vu[0] = 0.0, vu[ni] = 0.0;  // on the axis
  fu.resize(ni), fv.resize(ni);
  for (int i = 0; i < ni; ++i) fu[i] = 0.5 * (vu[i] + vu[i + 1]), fv[i] = 0.5 * (vv[i] + vv[i + 1]);
}

}  // namespace cosim::flow
