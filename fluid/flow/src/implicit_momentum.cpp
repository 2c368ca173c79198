// Backward-Euler momentum predictor with first-order implicit operator, see implicit_momentum.hpp.
#include "cosim/flow/implicit_momentum.hpp"

#include "cosim/common/threads.hpp"
#include "cosim/common/tridiagonal.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace cosim::flow {

void ImplicitMomentum::assemble(const FvMesh& m, const Viscosity& nu, double dt, const std::vector<double>& mflux) {
  mesh_ = &m;
  const int nc = m.cells(), nf = m.faces();
  diag_v_ = m.volume;
  to_minus_.assign(nf, 0.0), to_plus_.assign(nf, 0.0);
  for (int f = 0; f < nf; ++f) {
    const int a = m.minus[f], b = m.plus[f];
    const double diffusion = nu.at_face(f) * m.normal_coeff[f];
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
    for (int c = 0; c < nc; ++c) diag_u_[c] += dt * nu.at_cell(c) * m.wedge[c] / m.xc[c];
  factor_lines();
}

// Line i's row j couples to j -+ 1 through its eta faces (i, j) and (i, j + 1).
// The line's end faces (0 and nj) take no part: factor_ratio multiplies the
// first row's lower weight by zero, and the back substitution never reads the
// last row's ratio. Two lines and both components are factored together,
// their chains of divisions overlapping.
void ImplicitMomentum::factor_lines() {
  const FvMesh& m = *mesh_;
  const int ni = m.ni, nj = m.nj, nc = m.cells();
  const std::vector<double>* diag[2] = {&diag_u_, &diag_v_};
  for (LineFactors& f : factors_) f.inv.resize(nc), f.low.resize(nc), f.ratio.resize(nc);
  auto system = [&](int i, int k) -> RatioFactors {
    const int base = m.cell(i, 0);
    LineFactors& f = factors_[k];
    return {to_plus_.data() + m.eta_face(i, 0),
            diag[k]->data() + base,
            to_minus_.data() + m.eta_face(i, 1),
            f.inv.data() + base,
            f.low.data() + base,
            f.ratio.data() + base};
  };
  int i = 0;
  for (; i + 1 < ni; i += 2) factor_ratio<4>(nj, {system(i, 0), system(i, 1), system(i + 1, 0), system(i + 1, 1)});
  if (i < ni) factor_ratio<2>(nj, {system(i, 0), system(i, 1)});
}

// Line i of cells j = 0 .. nj-1 solved exactly with the i-neighbours held:
// the strong coupling across the thin wall cells is along j. The two
// components share the matrix's off-diagonals but not its diagonal (the hoop
// term), and never each other's values: each is relaxed on its own. The
// lines' factors are fixed for the whole solve (factor_lines), so a sweep only
// multiplies and adds: each component's right-hand sides in one vector loop,
// then the K components' elimination chains side by side. Component k's
// solution is scratch[k nj ...].
template <int K>
std::array<double, K> ImplicitMomentum::relax_lines(int i, const Components<const LineFactors, K>& factors,
                                                    const Components<const double, K>& r,
                                                    const Components<double, K>& d, double* scratch) const {
  const FvMesh& m = *mesh_;
  const int ni = m.ni, nj = m.nj, base = m.cell(i, 0);
  const double* from_before = to_plus_.data() + m.xi_face(i, 0);
  const double* from_after = to_minus_.data() + m.xi_face(i + 1, 0);
  for (int k = 0; k < K; ++k) {
    double* s = scratch + k * nj;
    const double *rk = r[k] + base, *dk = d[k] + base;
    if (i > 0 && i < ni - 1) {
#pragma omp simd
      for (int j = 0; j < nj; ++j) s[j] = rk[j] + from_before[j] * dk[j - nj] + from_after[j] * dk[j + nj];
    } else if (i > 0) {
#pragma omp simd
      for (int j = 0; j < nj; ++j) s[j] = rk[j] + from_before[j] * dk[j - nj];
    } else if (i < ni - 1) {
#pragma omp simd
      for (int j = 0; j < nj; ++j) s[j] = rk[j] + from_after[j] * dk[j + nj];
    } else {
      std::copy(rk, rk + nj, s);
    }
  }
  double y[K] = {};
  for (int j = 0; j < nj; ++j)
    for (int k = 0; k < K; ++k) {
      double& x = scratch[k * nj + j];
      x = y[k] = factored_forward(x, factors[k]->inv[base + j], factors[k]->low[base + j], y[k]);
    }
  std::array<double, K> change{};
  for (int j = nj - 1; j >= 0; --j)
    for (int k = 0; k < K; ++k) {
      double* x = scratch + k * nj;
      if (j < nj - 1) x[j] = ratio_back(x[j], factors[k]->ratio[base + j], x[j + 1]);
      change[k] = std::max(change[k], std::abs(x[j] - d[k][base + j]));
      d[k][base + j] = x[j];
    }
  return change;
}

// One symmetric sweep (i forward, then backward) of K components: per
// component the largest change and the largest |d| after it.
template <int K>
std::array<std::array<double, 2>, K> ImplicitMomentum::symmetric_sweep(const Components<const LineFactors, K>& factors,
                                                                       const Components<const double, K>& r,
                                                                       const Components<double, K>& d,
                                                                       double* scratch) const {
  const int ni = mesh_->ni, nc = mesh_->cells();
  std::array<std::array<double, 2>, K> sweep{};
  auto relax = [&](int i) {
    const std::array<double, K> change = relax_lines<K>(i, factors, r, d, scratch);
    for (int k = 0; k < K; ++k) sweep[k][0] = std::max(sweep[k][0], change[k]);
  };
  for (int i = 0; i < ni; ++i) relax(i);
  for (int i = ni - 1; i >= 0; --i) relax(i);
  for (int k = 0; k < K; ++k)
    for (int c = 0; c < nc; ++c) sweep[k][1] = std::max(sweep[k][1], std::abs(d[k][c]));
  return sweep;
}

ImplicitSolveReport ImplicitMomentum::solve(const std::vector<double>& ru, const std::vector<double>& rv,
                                            std::vector<double>& du, std::vector<double>& dv, double tolerance,
                                            int max_sweeps) const {
  const int nc = mesh_->cells(), nj = mesh_->nj;
  du.assign(nc, 0.0), dv.assign(nc, 0.0);
  ImplicitSolveReport report;
  scratch_.resize(2 * nj);
  // Symmetric line sweeps (i forward, then backward): a first-order upwind
  // operator is solved exactly by one sweep along the flow, and the flow
  // around the canopy runs both ways in i. The components go on two threads
  // when there are two: the same sweeps, identical results, and both stop at the
  // same sweep (the test takes the largest change and size of either, and a
  // maximum does not depend on the order it is taken in).
  std::array<double, 2> sweep_u{}, sweep_v{};
  const int threads = std::min(2, compute_threads());
  run_parallel(threads, [&] {
    const bool both = omp_get_num_threads() == 1;
    const bool takes_u = omp_get_thread_num() == 0, takes_v = omp_get_thread_num() == 1;
    for (;;) {
      if (both) {
        const auto sweep = symmetric_sweep<2>({&factors_[0], &factors_[1]}, {ru.data(), rv.data()},
                                              {du.data(), dv.data()}, scratch_.data());
        sweep_u = sweep[0], sweep_v = sweep[1];
      } else if (takes_u) {
        sweep_u = symmetric_sweep<1>({&factors_[0]}, {ru.data()}, {du.data()}, scratch_.data())[0];
      } else if (takes_v) {
        sweep_v = symmetric_sweep<1>({&factors_[1]}, {rv.data()}, {dv.data()}, scratch_.data() + nj)[0];
      }
#pragma omp barrier
      const double change = std::max(sweep_u[0], sweep_v[0]), size = std::max(sweep_u[1], sweep_v[1]);
      const double relative = size > 0 ? change / size : 0.0;
      const int sweeps = report.sweeps + 2;
#pragma omp barrier
#pragma omp single
      report.sweeps = sweeps, report.change = relative;
      if (relative <= tolerance || sweeps >= max_sweeps) break;
    }
  });
  return report;
}

}  // namespace cosim::flow
