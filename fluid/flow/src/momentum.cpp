// Convection (linear upwind, limited, on u - w), diffusion and hoop stress, see momentum.hpp.
#include "cosim/flow/momentum.hpp"

#include "cosim/flow/gradients.hpp"

namespace cosim::flow {

void momentum_rate(const FvMesh& m, const Boundaries& bc, const Viscosity& nu, const std::vector<double>& mflux,
                   const std::vector<double>& u, const std::vector<double>& v, MomentumWorkspace& w,
                   std::vector<double>& ru, std::vector<double>& rv) {
  const int nc = m.cells(), nf = m.faces();
  w.ub.assign(nf, 0.0), w.vb.assign(nf, 0.0);
  for (int f = 0; f < nf; ++f) {
    if (m.minus[f] >= 0 && m.plus[f] >= 0) continue;
    int c = m.inner_cell(f);
    boundary_velocity(m, bc, f, u[c], v[c], w.ub[f], w.vb[f]);
  }
  gauss_gradient_pair(m, u, w.ub, w.gux, w.guy, v, w.vb, w.gvx, w.gvy);
  w.lux = w.gux, w.luy = w.guy, w.lvx = w.gvx, w.lvy = w.gvy;
  limit_gradient_pair(m, u, w.ub, w.lux, w.luy, v, w.vb, w.lvx, w.lvy);

  ru.assign(nc, 0.0), rv.assign(nc, 0.0);
  for (int f = 0; f < nf; ++f) {
    const int a = m.minus[f], b = m.plus[f];
    const double mf = mflux[f];
    if (a >= 0 && b >= 0) {
      // Convection: upwind cell reconstructed to the face midpoint.
      int up = mf >= 0 ? a : b;
      double dx = m.fx[f] - m.xc[up], dy = m.fy[f] - m.yc[up];
      double uf = u[up] + w.lux[up] * dx + w.luy[up] * dy;
      double vf = v[up] + w.lvx[up] * dx + w.lvy[up] * dy;
      // Diffusion: two-point normal part plus non-orthogonal correction.
      double wb = m.plus_weight[f], wa = 1.0 - wb, an = m.normal_coeff[f];
      double ddx = m.xc[b] - m.xc[a], ddy = m.yc[b] - m.yc[a];
      double tx = m.sx[f] - an * ddx, ty = m.sy[f] - an * ddy;
      double du = an * (u[b] - u[a]) + (wa * w.gux[a] + wb * w.gux[b]) * tx + (wa * w.guy[a] + wb * w.guy[b]) * ty;
      double dv = an * (v[b] - v[a]) + (wa * w.gvx[a] + wb * w.gvx[b]) * tx + (wa * w.gvy[a] + wb * w.gvy[b]) * ty;
      const double nu_f = nu.at_face(f);
      double fu = nu_f * du - mf * uf, fv = nu_f * dv - mf * vf;  // transfer from a to b is -(this)
      ru[a] += fu, rv[a] += fv;
      ru[b] -= fu, rv[b] -= fv;
    } else {
      const int c = a >= 0 ? a : b;
      const double out = a >= 0 ? 1.0 : -1.0;  // orientation of S relative to the cell's outward normal
      const double outflow = out * mf;         // relative volume flux leaving the cell
      double uf, vf;
      if (outflow > 0) {
        double dx = m.fx[f] - m.xc[c], dy = m.fy[f] - m.yc[c];
        uf = u[c] + w.lux[c] * dx + w.luy[c] * dy;
        vf = v[c] + w.lvx[c] * dx + w.lvy[c] * dy;
      } else {
        uf = w.ub[f], vf = w.vb[f];
      }
      // Viscous flux through the outward face: two-point part along the
      // centre-to-face vector plus the non-orthogonal remainder from the cell
      // gradient (without it a skewed boundary row is first order).
      double an = m.normal_coeff[f];
      double tx = out * m.sx[f] - an * (m.fx[f] - m.xc[c]), ty = out * m.sy[f] - an * (m.fy[f] - m.yc[c]);
      const double nu_f = nu.at_face(f);
      ru[c] += nu_f * (an * (w.ub[f] - u[c]) + w.gux[c] * tx + w.guy[c] * ty) - outflow * uf;
      rv[c] += nu_f * (an * (w.vb[f] - v[c]) + w.gvx[c] * tx + w.gvy[c] * ty) - outflow * vf;
    }
  }
  if (m.geometry == Geometry::Axisymmetric)
    for (int c = 0; c < nc; ++c) ru[c] -= nu.at_cell(c) * u[c] * m.wedge[c] / m.xc[c];
}

}  // namespace cosim::flow
