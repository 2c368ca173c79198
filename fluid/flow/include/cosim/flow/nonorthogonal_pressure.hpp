// The non-orthogonal part of the face pressure gradient, implicit in the
// pressure equation (`pressure.nonorthogonal_correction`).
//
// The face gradient of a pressure-like field q through S_f splits into the
// compact two-point part and the rest (t_f = S_f - a_f d_f, a_f = |S|^2 / (S . d)):
//   grad(q)_f . S_f = a_f (q_N - q_P) + grad(q)_f . t_f,
// grad(q)_f the linear interpolation of the Gauss cell gradients (boundary
// values q_c: the Neumann boundary, as in the velocity correction). The
// projection of projection.hpp keeps only the first part; lagged across steps
// the second diverged on the C-9 grid (docs/validation.md §6). Here both are
// in the equation for the increment,
//   sum_f [a_f (q_P - q_N) - grad(q)_f . t_f] (+ links) = -sum_f F*_f,
// a non-symmetric 9-point operator, solved by restarted flexible GMRES
// (Saad 1993) right-preconditioned by the 5-point solve of pressure_solver.hpp
// (CG with its multigrid or incomplete Cholesky, to a loose tolerance); the
// predictor fluxes carry -(dt/rho) grad(p^n)_f . t_f, and the corrected fluxes
// F = F* - a_f (q_N - q_P) - grad(q)_f . t_f, so that F^{n+1} holds the full
// face gradient of p^{n+1}, with no lag.
#pragma once

#include "cosim/flow/fv_mesh.hpp"
#include "cosim/flow/pressure_solver.hpp"

#include <vector>

namespace cosim::flow {

class NonorthogonalPressure {
 public:
  // grad(q)_f . t_f on every interior face (0 on boundary faces).
  void face_terms(const FvMesh& mesh, const std::vector<double>& q, std::vector<double>& terms);
  // flux_f += scale * grad(q)_f . t_f on the interior faces.
  void add_to_fluxes(const FvMesh& mesh, const std::vector<double>& q, double scale, std::vector<double>& flux);
  // Solves the full operator for q (warm start from q) with the same
  // stopping test as PressureSolver::solve; `inner` holds the 5-point operator
  // (and the links) of this mesh.
  PressureSolveReport solve(const FvMesh& mesh, const std::vector<PressureLink>& links, PressureSolver& inner,
                            const std::vector<double>& b, std::vector<double>& q, double reference);

 private:
  void apply(const FvMesh& mesh, const std::vector<PressureLink>& links, const std::vector<double>& q,
             std::vector<double>& out);
  std::vector<double> faces_, gx_, gy_, terms_;
  std::vector<std::vector<double>> basis_, preconditioned_;  // FGMRES: V and Z
};

}  // namespace cosim::flow
