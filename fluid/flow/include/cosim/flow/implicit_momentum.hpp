// Linearly implicit momentum predictor (backward Euler in delta form), the
// alternative to the explicit Heun stages when the step is set by a few small
// cells (the canopy's edge) rather than by the flow's time scales:
//
//   (V^{n+1} - dt J) du = V^n u^n - V^{n+1} u^n + dt [R(u^n) + V f - V grad(p^n)/rho],
//   u* = u^n + du,
//
// R the full explicit rate of momentum.hpp (limited linear-upwind convection,
// viscous flux with its non-orthogonal correction, hoop stress) and J its
// first-order part: upwind convection by the relative flux F - G, the two-point
// viscous coefficient nu a_f and the hoop term. The high-order remainder is a
// deferred correction, so a steady state does not depend on J, and a uniform
// velocity stays uniform on a moving grid (GCL: both sides vanish). The matrix
// is strictly diagonally dominant (row sum of its off-diagonal magnitudes
// <= diagonal - V^n), so symmetric line Gauss–Seidel sweeps (lines along j,
// across the thin wall cells) converge at any CFL number; first order in time, like the rest of the step
// (ale_solver.hpp).
#pragma once

#include "cosim/flow/fv_mesh.hpp"
#include "cosim/flow/viscosity.hpp"

#include <array>
#include <vector>

namespace cosim::flow {

struct ImplicitSolveReport {
  int sweeps = 0;
  double change = 0.0;  // last sweep's max |change of du| / max |du|
};

class ImplicitMomentum {
 public:
  // Assembles V_new - dt J for the relative fluxes of this step [m^3/s per radian].
  void assemble(const FvMesh& mesh, const Viscosity& nu, double dt, const std::vector<double>& relative_flux);
  // Solves for both velocity increments; ru, rv are the right-hand sides
  // [m^4/s per radian], du, dv start from zero. The two components on two
  // threads when compute_threads() > 1 (cosim/common/threads.hpp), with results identical to one thread's.
  ImplicitSolveReport solve(const std::vector<double>& ru, const std::vector<double>& rv, std::vector<double>& du,
                            std::vector<double>& dv, double tolerance, int max_sweeps) const;

 private:
  // K velocity components' fields (u, v), relaxed together on one thread.
  template <typename T, int K>
  using Components = std::array<T*, K>;
  // One component's line factors by cell (factor_ratio's, cosim/common/tridiagonal.hpp):
  // 1 / beta, lower / beta and the back-substitution ratios upper / beta.
  struct LineFactors {
    std::vector<double> inv, low, ratio;
  };
  void factor_lines();
  template <int K>
  std::array<double, K> relax_lines(int i, const Components<const LineFactors, K>& factors,
                                    const Components<const double, K>& r, const Components<double, K>& d,
                                    double* scratch) const;
  template <int K>
  std::array<std::array<double, 2>, K> symmetric_sweep(const Components<const LineFactors, K>& factors,
                                                       const Components<const double, K>& r,
                                                       const Components<double, K>& d, double* scratch) const;

  const FvMesh* mesh_ = nullptr;         // the mesh of the last assemble()
  std::vector<double> diag_u_, diag_v_;  // the radial diagonal carries the hoop term as well
  // Per face: the weight of the plus cell in the minus cell's row (to_minus) and
  // of the minus cell in the plus cell's row (to_plus), both >= 0.
  std::vector<double> to_minus_, to_plus_;
  LineFactors factors_[2];               // u, v
  mutable std::vector<double> scratch_;  // the solution of one line, per component
};

}  // namespace cosim::flow
