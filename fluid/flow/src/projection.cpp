// Rhie–Chow fluxes, divergence and the projection's correction, see projection.hpp.
#include "cosim/flow/projection.hpp"

#include "cosim/flow/gradients.hpp"

#include <cmath>

namespace cosim::flow {

void pressure_boundary_values(const FvMesh& m, const std::vector<double>& p, const std::vector<double>& gx,
                              const std::vector<double>& gy, std::vector<double>& fv) {
  fv.resize(m.faces());
  const bool lin = !gx.empty();
  for (int f = 0; f < m.faces(); ++f) {
    if (m.minus[f] >= 0 && m.plus[f] >= 0) continue;
    int c = m.inner_cell(f);
    fv[f] = p[c] + (lin ? gx[c] * (m.fx[f] - m.xc[c]) + gy[c] * (m.fy[f] - m.yc[c]) : 0.0);
  }
}

void predictor_fluxes(const FvMesh& m, const Boundaries& bc, const std::vector<double>& u, const std::vector<double>& v,
                      const std::vector<double>& p, const std::vector<double>& gpx, const std::vector<double>& gpy,
                      double k, const std::vector<double>& G, std::vector<double>& F) {
  const int nf = m.faces();
  F.assign(nf, 0.0);
  double imbalance = 0.0, far_area = 0.0;
  for (int f = 0; f < nf; ++f) {
    const int a = m.minus[f], b = m.plus[f];
    if (a >= 0 && b >= 0) {
      double wb = m.plus_weight[f], wa = 1.0 - wb;
      double uf = wa * u[a] + wb * u[b], vf = wa * v[a] + wb * v[b];
      // Rhie–Chow: the interpolated cell gradient (inside u*) is replaced by the
      // compact normal difference a_f (p_N - p_P). The face's non-orthogonal part
      // (grad p . t, t = S - a_f d) is deliberately NOT added here: lagged across
      // steps it is the iteration p <- p - L_o^-1 L_t p, whose amplification
      // exceeds 1 on skewed high-aspect cells (the C-9 grid: 38 deg, aspect ~10,
      // sign-alternating growth of ~1.2 per step whatever dt; docs/validation.md 6).
      // The flux error this leaves is (dt/rho) grad p . t, O(dt), not O(1).
      double gs = (wa * gpx[a] + wb * gpx[b]) * m.sx[f] + (wa * gpy[a] + wb * gpy[b]) * m.sy[f];
      F[f] = uf * m.sx[f] + vf * m.sy[f] + k * (gs - m.normal_coeff[f] * (p[b] - p[a]));
      continue;
    }
    int pos = 0;
    Side s = m.side(f, &pos);
    const BoundarySide& side = bc[s];
    switch (side.kind) {
      case BoundaryKind::Wall:
        F[f] = G.empty() ? 0.0 : G[f];
        break;
      case BoundaryKind::FarField:
        F[f] = side.u[pos] * m.sx[f] + side.v[pos] * m.sy[f];
        far_area += m.area[f];
        break;
      case BoundaryKind::Axis:
      case BoundaryKind::Symmetry:
        F[f] = 0.0;
        break;
    }
    imbalance += (a >= 0 ? 1.0 : -1.0) * F[f];  // outward
  }
  // The far field absorbs the net boundary flux (round-off, or a body whose
  // enclosed volume changes) so that the Neumann pressure problem is compatible.
  if (far_area > 0 && imbalance != 0.0)
    for (int f = 0; f < nf; ++f) {
      if (m.minus[f] >= 0 && m.plus[f] >= 0) continue;
      if (bc[m.side(f)].kind != BoundaryKind::FarField) continue;
      double out = m.minus[f] >= 0 ? 1.0 : -1.0;
      F[f] -= out * imbalance * m.area[f] / far_area;
    }
}

void divergence(const FvMesh& m, const std::vector<double>& F, std::vector<double>& div) {
  div.assign(m.cells(), 0.0);
  for (int f = 0; f < m.faces(); ++f) {
    if (m.minus[f] >= 0) div[m.minus[f]] += F[f];
    if (m.plus[f] >= 0) div[m.plus[f]] -= F[f];
  }
}

void correct_fluxes(const FvMesh& m, const std::vector<double>& q, std::vector<double>& F) {
  for (int f = 0; f < m.faces(); ++f) {
    int a = m.minus[f], b = m.plus[f];
    if (a >= 0 && b >= 0) F[f] -= m.normal_coeff[f] * (q[b] - q[a]);
  }
}

void correct_velocity(const FvMesh& m, const std::vector<double>& q, std::vector<double>& u, std::vector<double>& v,
                      std::vector<double>& fv, std::vector<double>& gx, std::vector<double>& gy) {
  pressure_boundary_values(m, q, {}, {}, fv);
  gauss_gradient(m, q, fv, gx, gy);
  for (int c = 0; c < m.cells(); ++c) u[c] -= gx[c], v[c] -= gy[c];
}

}  // namespace cosim::flow
