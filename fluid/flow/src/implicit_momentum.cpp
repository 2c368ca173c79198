// Backward-Euler momentum predictor with first-order implicit operator, see implicit_momentum.hpp.
#include "cosim/flow/implicit_momentum.hpp"

#include <algorithm>
#include <cmath>

namespace cosim::flow {

void ImplicitMomentum::assemble(const FvMesh& m, double nu, double dt, const std::vector<double>& mflux) {
  mesh_ = &m;
  const int nc = m.cells(), nf = m.faces();
  diag_v_ = m.volume;
  to_minus_.assign(nf, 0.0), to_plus_.assign(nf, 0.0);
  for (int f = 0; f < nf; ++f) {
    const int a = m.minus[f], b = m.plus[f];
    const double diffusion = nu * m.normal_coeff[f];
    if (a >= 0 && b >= 0) {
      // Upwind: the downwind row takes the upwind cell's value, the upwind row loses it.
      const double forward = std::max(mflux[f], 0.0), backward = std::max(-mflux[f], 0.0);
      diag_v_[a] += dt * (forward + diffusion), diag_v_[b] += dt * (backward + diffusion);
      to_minus_[f] = dt * (backward + diffusion), to_plus_[f] = dt * (forward + diffusion);
    } else {
      const int c = a >= 0 ? a : b;
      const double outflow = (a >= 0 ? 1.0 : -1.0) * mflux[f];
      diag_v_[c] += dt * (std::max(outflow, 0.0) + diffusion);
    }
  }
  diag_u_ = diag_v_;
  if (m.geometry == Geometry::Axisymmetric)
    for (int c = 0; c < nc; ++c) diag_u_[c] += dt * nu * m.wedge[c] / m.xc[c];
}

// Line i of cells j = 0 .. nj-1 solved exactly (Thomas) with the i-neighbours
// held: the strong coupling across the thin wall cells is along j.
double ImplicitMomentum::relax_line(int i, const std::vector<double>& ru, const std::vector<double>& rv,
                                    std::vector<double>& du, std::vector<double>& dv) const {
  const FvMesh& m = *mesh_;
  const int ni = m.ni, nj = m.nj, base = m.cell(i, 0);
  double* cu = scratch_.data();
  double* cv = cu + nj;
  double* xu = cv + nj;
  double* xv = xu + nj;
  // Forward elimination of  d_j x_j - lower_j x_(j-1) - upper_j x_(j+1) = rhs_j.
  for (int j = 0; j < nj; ++j) {
    const int c = base + j;
    double su = ru[c], sv = rv[c];
    if (i > 0) {
      const double w = to_plus_[m.xi_face(i, j)];
      su += w * du[c - nj], sv += w * dv[c - nj];
    }
    if (i < ni - 1) {
      const double w = to_minus_[m.xi_face(i + 1, j)];
      su += w * du[c + nj], sv += w * dv[c + nj];
    }
    const double lower = j > 0 ? to_plus_[m.eta_face(i, j)] : 0.0;
    const double upper = j < nj - 1 ? to_minus_[m.eta_face(i, j + 1)] : 0.0;
    const double cu_prev = j > 0 ? cu[j - 1] : 0.0, cv_prev = j > 0 ? cv[j - 1] : 0.0;
    const double xu_prev = j > 0 ? xu[j - 1] : 0.0, xv_prev = j > 0 ? xv[j - 1] : 0.0;
    const double bu = diag_u_[c] - lower * cu_prev, bv = diag_v_[c] - lower * cv_prev;
    cu[j] = upper / bu, cv[j] = upper / bv;
    xu[j] = (su + lower * xu_prev) / bu, xv[j] = (sv + lower * xv_prev) / bv;
  }
  double change = 0;
  for (int j = nj - 1; j >= 0; --j) {
    if (j < nj - 1) xu[j] += cu[j] * xu[j + 1], xv[j] += cv[j] * xv[j + 1];
    const int c = base + j;
    change = std::max(change, std::max(std::abs(xu[j] - du[c]), std::abs(xv[j] - dv[c])));
    du[c] = xu[j], dv[c] = xv[j];
  }
  return change;
}

ImplicitSolveReport ImplicitMomentum::solve(const std::vector<double>& ru, const std::vector<double>& rv,
                                            std::vector<double>& du, std::vector<double>& dv, double tolerance,
                                            int max_sweeps) const {
  const int ni = mesh_->ni, nc = mesh_->cells();
  du.assign(nc, 0.0), dv.assign(nc, 0.0);
  ImplicitSolveReport report;
  scratch_.resize(4 * mesh_->nj);
  // Symmetric line sweeps (i forward, then backward): a first-order upwind
  // operator is solved exactly by one sweep along the flow, and the flow
  // around the canopy runs both ways in i.
  while (report.sweeps < max_sweeps) {
    double change = 0;
    for (int i = 0; i < ni; ++i) change = std::max(change, relax_line(i, ru, rv, du, dv));
    for (int i = ni - 1; i >= 0; --i) change = std::max(change, relax_line(i, ru, rv, du, dv));
    report.sweeps += 2;
    double size = 0;
    for (int c = 0; c < nc; ++c) size = std::max(size, std::max(std::abs(du[c]), std::abs(dv[c])));
    report.change = size > 0 ? change / size : 0.0;
    if (report.change <= tolerance) break;
  }
  return report;
}

}  // namespace cosim::flow
