// Cell volumes, centroids and face area vectors per radian (Pappus), see fv_mesh.hpp.
#include "cosim/flow/fv_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cosim::flow {

double polygon_volume(const double* x, const double* y, int n, Geometry geometry) {
  // Green's theorem, edge by edge: area = sum (x_k y_k+1 - x_k+1 y_k) / 2 and
  // first moment about the axis = sum (x_k + x_k+1)(x_k y_k+1 - x_k+1 y_k) / 6.
  // The sum is divided once, not term by term: a division costs as much as the
  // rest of an edge, and this runs for every face and cell at every step.
  const bool axi = geometry == Geometry::Axisymmetric;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    int l = k + 1 == n ? 0 : k + 1;
    double cross = x[k] * y[l] - x[l] * y[k];
    sum += axi ? (x[k] + x[l]) * cross : cross;
  }
  return axi ? sum / 6.0 : sum / 2.0;
}

Side FvMesh::side(int f, int* k) const {
  if (f < nxi()) {
    int i = f / nj, j = f % nj;
    if (k) *k = j;
    return i == 0 ? Side::West : (i == ni ? Side::East : Side::Interior);
  }
  int e = f - nxi(), i = e / (nj + 1), j = e % (nj + 1);
  if (k) *k = i;
  return j == 0 ? Side::South : (j == nj ? Side::North : Side::Interior);
}

int FvMesh::boundary_face(Side s, int k) const {
  switch (s) {
    case Side::West:
      return xi_face(0, k);
    case Side::East:
      return xi_face(ni, k);
    case Side::South:
      return eta_face(k, 0);
    case Side::North:
      return eta_face(k, nj);
    default:
      throw std::logic_error("boundary_face: interior side");
  }
}

FvMesh build_mesh(const StructuredGrid& g, Geometry geometry) {
  FvMesh m;
  m.ni = g.ni, m.nj = g.nj, m.geometry = geometry;
  const int nf = m.faces();
  m.minus.assign(nf, -1), m.plus.assign(nf, -1);
  for (int i = 0; i <= g.ni; ++i)
    for (int j = 0; j < g.nj; ++j) {
      int f = m.xi_face(i, j);
      if (i > 0) m.minus[f] = m.cell(i - 1, j);
      if (i < g.ni) m.plus[f] = m.cell(i, j);
    }
  for (int i = 0; i < g.ni; ++i)
    for (int j = 0; j <= g.nj; ++j) {
      int f = m.eta_face(i, j);
      if (j > 0) m.minus[f] = m.cell(i, j - 1);
      if (j < g.nj) m.plus[f] = m.cell(i, j);
    }
  update_mesh(g, m);
  return m;
}

void update_mesh(const StructuredGrid& g, FvMesh& m) {
  if (g.ni != m.ni || g.nj != m.nj) throw std::invalid_argument("update_mesh: grid size differs from the mesh");
  const bool axi = m.geometry == Geometry::Axisymmetric;
  const int nc = m.cells(), nf = m.faces();
  m.volume.resize(nc), m.xc.resize(nc), m.yc.resize(nc), m.wedge.assign(nc, 0.0);
  for (int i = 0; i < g.ni; ++i)
    for (int j = 0; j < g.nj; ++j) {
      double x[4] = {g.X(i, j), g.X(i + 1, j), g.X(i + 1, j + 1), g.X(i, j + 1)};
      double y[4] = {g.Y(i, j), g.Y(i + 1, j), g.Y(i + 1, j + 1), g.Y(i, j + 1)};
      // Green's theorem edge by edge, as polygon_volume: the axial first moment
      // is the axisymmetric volume per radian, so both agree to the last bit.
      double area = 0, mx = 0, my = 0;
      for (int k = 0; k < 4; ++k) {
        int l = k == 3 ? 0 : k + 1;
        double cross = x[k] * y[l] - x[l] * y[k];
        area += cross, mx += (x[k] + x[l]) * cross, my += (y[k] + y[l]) * cross;
      }
      area /= 2, mx /= 6, my /= 6;
      int c = m.cell(i, j);
      if (!(area > 0))
        throw std::runtime_error("fluid mesh: cell (" + std::to_string(i) + ", " + std::to_string(j) +
                                 ") has non-positive area " + std::to_string(area) + " m^2 (folded grid)");
      m.xc[c] = mx / area, m.yc[c] = my / area;
      m.volume[c] = axi ? mx : area;
    }
  m.sx.resize(nf), m.sy.resize(nf), m.fx.resize(nf), m.fy.resize(nf), m.area.resize(nf);
  m.plus_weight.assign(nf, 0.0), m.normal_coeff.resize(nf);
  auto set_face = [&](int f, double xa, double ya, double xb, double yb, bool xi_face) {
    double dx = xb - xa, dy = yb - ya, rm = 0.5 * (xa + xb);
    double scale = axi ? rm : 1.0;
    // xi faces: rotate the edge clockwise (+i); eta faces: counter-clockwise (+j).
    m.sx[f] = (xi_face ? dy : -dy) * scale;
    m.sy[f] = (xi_face ? -dx : dx) * scale;
    m.fx[f] = 0.5 * (xa + xb), m.fy[f] = 0.5 * (ya + yb);
  };
  for (int i = 0; i <= g.ni; ++i)
    for (int j = 0; j < g.nj; ++j) set_face(m.xi_face(i, j), g.X(i, j), g.Y(i, j), g.X(i, j + 1), g.Y(i, j + 1), true);
  for (int i = 0; i < g.ni; ++i)
    for (int j = 0; j <= g.nj; ++j)
      set_face(m.eta_face(i, j), g.X(i, j), g.Y(i, j), g.X(i + 1, j), g.Y(i + 1, j), false);
  for (int f = 0; f < nf; ++f) {
    int a = m.minus[f], b = m.plus[f];
    double s2 = m.sx[f] * m.sx[f] + m.sy[f] * m.sy[f];
    m.area[f] = std::sqrt(s2);
    if (a >= 0) m.wedge[a] += m.sx[f];
    if (b >= 0) m.wedge[b] -= m.sx[f];
    if (a >= 0 && b >= 0) {
      double dx = m.xc[b] - m.xc[a], dy = m.yc[b] - m.yc[a];
      double dd = dx * dx + dy * dy;
      // Weight of the plus cell: projection of (face - minus centre) on d.
      m.plus_weight[f] = ((m.fx[f] - m.xc[a]) * dx + (m.fy[f] - m.yc[a]) * dy) / dd;
      double sd = m.sx[f] * dx + m.sy[f] * dy;
      m.normal_coeff[f] = s2 > 0 ? s2 / sd : 0.0;
    } else {
      int c = a >= 0 ? a : b;
      double sd = std::abs(m.sx[f] * (m.fx[f] - m.xc[c]) + m.sy[f] * (m.fy[f] - m.yc[c]));
      m.normal_coeff[f] = s2 > 0 ? s2 / sd : 0.0;
    }
  }
  if (!axi) std::fill(m.wedge.begin(), m.wedge.end(), 0.0);  // exactly zero, not round-off
}

}  // namespace cosim::flow
