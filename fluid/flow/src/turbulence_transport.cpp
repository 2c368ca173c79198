// The Spalart–Allmaras transport on the moving grid, see turbulence_transport.hpp.
#include "cosim/flow/turbulence_transport.hpp"

#include "cosim/common/tridiagonal.hpp"
#include "cosim/flow/divergence_guard.hpp"
#include "cosim/flow/gradients.hpp"
#include "cosim/physics/sheet_distance.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cosim::flow {
namespace {

// The vertices along one side of the grid, in order (a wall's polyline).
physics::SheetDistance side_polyline(const StructuredGrid& g, Side side) {
  std::vector<double> r, y;
  const bool along_i = side == Side::South || side == Side::North;
  const int n = along_i ? g.ni : g.nj;
  for (int k = 0; k <= n; ++k) {
    const int i = along_i ? k : (side == Side::West ? 0 : g.ni);
    const int j = along_i ? (side == Side::South ? 0 : g.nj) : k;
    r.push_back(g.X(i, j)), y.push_back(g.Y(i, j));
  }
  return physics::SheetDistance(r, y);
}

// The coefficient of the other cell of face f in the row of cell c.
double weight_in_row(const FvMesh& m, const std::vector<double>& to_minus, const std::vector<double>& to_plus, int f,
                     int c) {
  return c == m.minus[f] ? to_minus[f] : to_plus[f];
}

}  // namespace

void SaTransport::update_distance(const StructuredGrid& grid, const FvMesh& m, const Boundaries& bc) {
  distance_.assign(m.cells(), 1e300);  // no wall: no destruction
  std::vector<double> d(m.cells());
  for (int s = 0; s < 4; ++s) {
    const Side side = static_cast<Side>(s);
    if (bc[side].kind != BoundaryKind::Wall) continue;
    side_polyline(grid, side).distances(m.xc.data(), m.yc.data(), m.cells(), d.data());
    for (int c = 0; c < m.cells(); ++c) distance_[c] = std::min(distance_[c], d[c]);
  }
}

void SaTransport::effective_viscosity(const FvMesh& m, const Boundaries& bc, double nu,
                                      const std::vector<double>& nu_tilde, std::vector<double>& at_faces,
                                      std::vector<double>& at_cells) const {
  const int nc = m.cells(), nf = m.faces();
  at_cells.resize(nc), at_faces.resize(nf);
  for (int c = 0; c < nc; ++c) at_cells[c] = nu + closure_.eddy_viscosity(nu_tilde[c], nu);
  const double far = nu + closure_.eddy_viscosity(freestream(nu), nu);
  for (int f = 0; f < nf; ++f) {
    const int a = m.minus[f], b = m.plus[f];
    if (a >= 0 && b >= 0) {
      at_faces[f] = 0.5 * (at_cells[a] + at_cells[b]);
      continue;
    }
    switch (bc[m.side(f)].kind) {
      case BoundaryKind::Wall:
        at_faces[f] = nu;
        break;
      case BoundaryKind::FarField:
        at_faces[f] = far;
        break;
      default:
        at_faces[f] = at_cells[m.inner_cell(f)];
    }
  }
}

void SaTransport::assemble(const FvMesh& m, const Boundaries& bc, double nu, double dt,
                           const std::vector<double>& volume_before, const std::vector<double>& rel,
                           const std::vector<double>& vorticity, const std::vector<double>& nu_tilde) {
  const physics::SpalartAllmarasConstants& k = closure_.constants();
  const int nc = m.cells(), nf = m.faces();
  const double nu_far = freestream(nu);
  // nu~ at the boundary faces, for its gradient: 0 at walls, the free stream's, or the cell's.
  nb_.assign(nf, 0.0);
  for (int f = 0; f < nf; ++f) {
    if (m.minus[f] >= 0 && m.plus[f] >= 0) continue;
    const BoundaryKind kind = bc[m.side(f)].kind;
    nb_[f] = kind == BoundaryKind::Wall ? 0.0 : kind == BoundaryKind::FarField ? nu_far : nu_tilde[m.inner_cell(f)];
  }
  gauss_gradient(m, nu_tilde, nb_, gnx_, gny_);

  diag_.resize(nc), rhs_.resize(nc);
  for (int c = 0; c < nc; ++c) {
    const physics::SaSourceTerms s = closure_.source_terms(nu_tilde[c], nu, vorticity[c], distance_[c]);
    const double cross = k.c_b2 / k.sigma * (gnx_[c] * gnx_[c] + gny_[c] * gny_[c]);
    diag_[c] = m.volume[c] * (1.0 + dt * s.destruction_rate);
    rhs_[c] = volume_before[c] * nu_tilde[c] + dt * m.volume[c] * (s.production + cross);
  }
  to_minus_.assign(nf, 0.0), to_plus_.assign(nf, 0.0);
  for (int f = 0; f < nf; ++f) {
    const int a = m.minus[f], b = m.plus[f];
    if (a >= 0 && b >= 0) {
      const double diffusion = (nu + 0.5 * (nu_tilde[a] + nu_tilde[b])) / k.sigma * m.normal_coeff[f];
      const double forward = std::max(rel[f], 0.0), backward = std::max(-rel[f], 0.0);
      diag_[a] += dt * (forward + diffusion), diag_[b] += dt * (backward + diffusion);
      to_minus_[f] = dt * (backward + diffusion), to_plus_[f] = dt * (forward + diffusion);
      continue;
    }
    const int c = a >= 0 ? a : b;
    const double outflow = (a >= 0 ? 1.0 : -1.0) * rel[f];
    diag_[c] += dt * std::max(outflow, 0.0);
    const BoundaryKind kind = bc[m.side(f)].kind;
    if (kind != BoundaryKind::Wall && kind != BoundaryKind::FarField) continue;  // no flux of nu~
    const double wall_value = kind == BoundaryKind::Wall ? 0.0 : nu_far;
    const double diffusion = (nu + wall_value) / k.sigma * m.normal_coeff[f];
    diag_[c] += dt * diffusion;
    rhs_[c] += dt * (diffusion + std::max(-outflow, 0.0)) * wall_value;
  }
}

void SaTransport::factor_lines(const FvMesh& m) {
  // Per cell (lines of constant i are contiguous, c = i nj + j): the couplings
  // to its eta neighbours (the line's tridiagonal rows, factored once) and to
  // its xi neighbours (taken at their latest values in each sweep).
  const int ni = m.ni, nj = m.nj, nc = m.cells();
  below_.assign(nc, 0.0), above_.assign(nc, 0.0), before_.assign(nc, 0.0), after_.assign(nc, 0.0);
  inv_pivot_.resize(nc), l_over_pivot_.resize(nc), g_.resize(nc);
  for (int i = 0; i < ni; ++i)
    for (int j = 0; j < nj; ++j) {
      const int c = m.cell(i, j);
      if (j > 0) below_[c] = weight_in_row(m, to_minus_, to_plus_, m.eta_face(i, j), c);
      if (j < nj - 1) above_[c] = weight_in_row(m, to_minus_, to_plus_, m.eta_face(i, j + 1), c);
      if (i > 0) before_[c] = weight_in_row(m, to_minus_, to_plus_, m.xi_face(i, j), c);
      if (i < ni - 1) after_[c] = weight_in_row(m, to_minus_, to_plus_, m.xi_face(i + 1, j), c);
    }
  for (int i = 0; i < ni; ++i) {
    const int o = i * nj;
    factor_ratio(nj, below_.data() + o, diag_.data() + o, above_.data() + o, inv_pivot_.data() + o,
                 l_over_pivot_.data() + o, g_.data() + o);
  }
}

int SaTransport::solve(const FvMesh& m, std::vector<double>& x) {
  const int ni = m.ni, nj = m.nj;
  y_.resize(nj);
  // Line i solved with its neighbours' latest values; returns the largest change.
  auto relax_line = [&](int i) {
    const int o = i * nj;
    double y_before = 0.0;
    for (int j = 0; j < nj; ++j) {
      const int c = o + j;
      double s = rhs_[c];
      if (i > 0) s += before_[c] * x[c - nj];
      if (i < ni - 1) s += after_[c] * x[c + nj];
      y_[j] = y_before = factored_forward(s, inv_pivot_[c], l_over_pivot_[c], y_before);
    }
    double change = 0.0, x_after = 0.0;
    for (int j = nj - 1; j >= 0; --j) {
      const int c = o + j;
      const double value = ratio_back(y_[j], g_[c], x_after);
      change = std::max(change, std::abs(value - x[c]));
      x[c] = x_after = value;
    }
    return change;
  };
  int sweeps = 0;
  while (sweeps < settings_.max_sweeps) {
    double change = 0.0;
    for (int i = 0; i < ni; ++i) change = std::max(change, relax_line(i));
    for (int i = ni - 1; i >= 0; --i) change = std::max(change, relax_line(i));
    sweeps += 2;
    const double scale = *std::max_element(x.begin(), x.end());
    if (!(change > settings_.tolerance * scale)) break;
  }
  return sweeps;
}

TurbulenceReport SaTransport::advance(const FvMesh& m, const Boundaries& bc, double nu, double dt,
                                      const std::vector<double>& volume_before, const std::vector<double>& rel,
                                      const std::vector<double>& vorticity, std::vector<double>& nu_tilde, long step,
                                      double t) {
  assemble(m, bc, nu, dt, volume_before, rel, vorticity, nu_tilde);
  factor_lines(m);
  TurbulenceReport report;
  report.sweeps = solve(m, nu_tilde);
  for (int c = 0; c < m.cells(); ++c) {
    if (!(nu_tilde[c] >= 0.0) || !std::isfinite(nu_tilde[c])) {
      std::ostringstream o;
      o << "turbulence: nu_tilde = " << nu_tilde[c] << " m^2/s at cell (i=" << c / m.nj << ", j=" << c % m.nj
        << ") at step " << step << ", t = " << t << " s (negative or not finite)";
      throw DivergenceError(o.str(), step, t, c / m.nj, c % m.nj);
    }
    report.max_eddy_viscosity_ratio =
        std::max(report.max_eddy_viscosity_ratio, closure_.eddy_viscosity(nu_tilde[c], nu) / nu);
  }
  return report;
}

}  // namespace cosim::flow
