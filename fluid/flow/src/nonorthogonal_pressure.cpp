// The 9-point pressure operator with the non-orthogonal face terms and its
// FGMRES solve, see nonorthogonal_pressure.hpp.
#include "cosim/flow/nonorthogonal_pressure.hpp"

#include "cosim/flow/gradients.hpp"
#include "cosim/flow/projection.hpp"

#include <algorithm>
#include <cmath>

namespace cosim::flow {

namespace {
double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}
// The inner 5-point solve stops at this fraction of its right-hand side's norm:
// the flexible outer iteration absorbs an inexact preconditioner.
constexpr double kInnerTolerance = 1e-2;
constexpr int kRestart = 30;
}  // namespace

void NonorthogonalPressure::face_terms(const FvMesh& m, const std::vector<double>& q, std::vector<double>& terms) {
  pressure_boundary_values(m, q, {}, {}, faces_);
  gauss_gradient(m, q, faces_, gx_, gy_);
  terms.assign(m.faces(), 0.0);
  for (int f = 0; f < m.faces(); ++f) {
    const int a = m.minus[f], b = m.plus[f];
    if (a < 0 || b < 0) continue;
    const double wb = m.plus_weight[f], wa = 1.0 - wb, an = m.normal_coeff[f];
    const double tx = m.sx[f] - an * (m.xc[b] - m.xc[a]), ty = m.sy[f] - an * (m.yc[b] - m.yc[a]);
    terms[f] = (wa * gx_[a] + wb * gx_[b]) * tx + (wa * gy_[a] + wb * gy_[b]) * ty;
  }
}

void NonorthogonalPressure::add_to_fluxes(const FvMesh& m, const std::vector<double>& q, double scale,
                                          std::vector<double>& flux) {
  face_terms(m, q, terms_);
  for (int f = 0; f < m.faces(); ++f) flux[f] += scale * terms_[f];
}

// (A q)_P = sum_f a_f (q_P - q_N) - sum_f(out of P) grad(q)_f . t_f + links.
void NonorthogonalPressure::apply(const FvMesh& m, const std::vector<PressureLink>& links, const std::vector<double>& q,
                                  std::vector<double>& out) {
  face_terms(m, q, terms_);
  out.assign(m.cells(), 0.0);
  for (int f = 0; f < m.faces(); ++f) {
    const int a = m.minus[f], b = m.plus[f];
    if (a < 0 || b < 0) continue;
    // The face's full gradient flux a -> b; it leaves a and enters b.
    const double g = m.normal_coeff[f] * (q[b] - q[a]) + terms_[f];
    out[a] -= g, out[b] += g;
  }
  for (const PressureLink& l : links) {
    const double g = l.coefficient * (q[l.a] - q[l.b]);
    out[l.a] += g, out[l.b] -= g;
  }
}

PressureSolveReport NonorthogonalPressure::solve(const FvMesh& m, const std::vector<PressureLink>& links,
                                                 PressureSolver& inner, const std::vector<double>& b,
                                                 std::vector<double>& q, double reference) {
  const int n = m.cells();
  const double tolerance = inner.settings().tolerance;
  const int max_iterations = inner.settings().max_iterations;
  if (!(reference > 0)) reference = std::max(std::sqrt(dot(b, b)), 1e-300);
  const double target = tolerance * reference;
  basis_.resize(kRestart + 1), preconditioned_.resize(kRestart);
  std::vector<double> r(n), w(n), g(kRestart + 1), cs(kRestart), sn(kRestart), y(kRestart);
  std::vector<std::vector<double>> h(kRestart + 1, std::vector<double>(kRestart, 0.0));
  auto residual = [&]() {
    apply(m, links, q, w);
    for (int c = 0; c < n; ++c) r[c] = b[c] - w[c];
    return std::sqrt(dot(r, r));
  };
  PressureSolveReport report;
  int outer = 0;
  double beta = residual();
  while (beta > target && outer < max_iterations) {
    basis_[0].resize(n);
    for (int c = 0; c < n; ++c) basis_[0][c] = r[c] / beta;
    std::fill(g.begin(), g.end(), 0.0);
    g[0] = beta;
    int k = 0;
    for (; k < kRestart && outer < max_iterations; ++k) {
      ++outer;
      // z_k = M^-1 v_k: the 5-point solve from zero, to kInnerTolerance of |v_k| = 1.
      std::vector<double>& z = preconditioned_[k];
      z.assign(n, 0.0);
      report.iterations += inner.solve(basis_[k], z, kInnerTolerance / tolerance).iterations;
      apply(m, links, z, w);
      // Arnoldi, modified Gram–Schmidt.
      for (int i = 0; i <= k; ++i) {
        h[i][k] = dot(w, basis_[i]);
        for (int c = 0; c < n; ++c) w[c] -= h[i][k] * basis_[i][c];
      }
      h[k + 1][k] = std::sqrt(dot(w, w));
      basis_[k + 1].resize(n);
      if (h[k + 1][k] > 0)
        for (int c = 0; c < n; ++c) basis_[k + 1][c] = w[c] / h[k + 1][k];
      // Givens rotations keep H upper triangular; |g_{k+1}| is the residual norm.
      for (int i = 0; i < k; ++i) {
        const double t = cs[i] * h[i][k] + sn[i] * h[i + 1][k];
        h[i + 1][k] = -sn[i] * h[i][k] + cs[i] * h[i + 1][k];
        h[i][k] = t;
      }
      const double d = std::hypot(h[k][k], h[k + 1][k]);
      cs[k] = d > 0 ? h[k][k] / d : 1.0, sn[k] = d > 0 ? h[k + 1][k] / d : 0.0;
      h[k][k] = d, h[k + 1][k] = 0.0;
      g[k + 1] = -sn[k] * g[k], g[k] = cs[k] * g[k];
      if (std::abs(g[k + 1]) <= target || h[k][k] == 0.0) {
        ++k;
        break;
      }
    }
    for (int i = k - 1; i >= 0; --i) {
      double s = g[i];
      for (int l = i + 1; l < k; ++l) s -= h[i][l] * y[l];
      y[i] = h[i][i] != 0.0 ? s / h[i][i] : 0.0;
    }
    for (int i = 0; i < k; ++i)
      for (int c = 0; c < n; ++c) q[c] += y[i] * preconditioned_[i][c];
    const double previous = beta;
    beta = residual();              // recomputed, not the recursive estimate
    if (!(beta < previous)) break;  // stagnation: report it, do not loop
  }
  report.residual = beta / reference;
  report.converged = report.residual <= 10 * tolerance;
  return report;
}

}  // namespace cosim::flow
