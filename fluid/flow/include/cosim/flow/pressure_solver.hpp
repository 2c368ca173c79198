// The pressure equation's linear solve.
//
// The matrix is the two-point (orthogonal) part of the face-gradient operator,
//   (A q)_P = sum_f a_f (q_P - q_N),   a_f = |S_f|^2 / (S_f . d_f),
// symmetric positive semi-definite (pure Neumann: the boundary fluxes are
// prescribed); one cell is tied to zero by an extra diagonal term so that A is
// definite. Its pattern (5-point, structured) never changes, only its values
// as the grid moves. Methods:
//   "cg_ic": Eigen ConjugateGradient preconditioned by IncompleteCholesky; the
//            symbolic analysis (ordering) is done once, the factorisation refilled.
//   "cg_mg": conjugate gradients preconditioned by one geometric multigrid
//            V-cycle on the structured grid (coarsening i and j by two,
//            Galerkin-free rediscretisation by summing face coefficients), so
//            iterations stay nearly flat under refinement.
// Porous baffles (porous_wall.hpp) add links: an extra coefficient k between
// two cells that are not grid neighbours, (A q)_a += k (q_a - q_b) and the
// same for b, so A stays symmetric positive semi-definite. The incomplete
// Cholesky takes them as matrix entries; the multigrid either carries them to
// every level (summed per coarse cell pair, like the face coefficients of a
// face of the coarse cell: k has no distance in it) or leaves them out of the
// V-cycle, which then preconditions the 5-point part alone
// (`links_in_preconditioner`).
// Both warm-start from the caller's x. The stopping test is relative to a
// reference norm the caller supplies (the size of the fluxes, not of the
// divergence), so a nearly divergence-free predictor costs no iterations.
#pragma once

#include "cosim/flow/fv_mesh.hpp"

#include <memory>
#include <string>
#include <vector>

namespace cosim::flow {

enum class PressureMethod { ConjugateGradientIC, ConjugateGradientMultigrid };

struct PressureSolverSettings {
  // The case file's defaults (fluid.pressure, docs/fluid.md).
  PressureMethod method = PressureMethod::ConjugateGradientMultigrid;
  double tolerance = 1e-9;  // residual / reference norm
  int max_iterations = 500;
  bool links_in_preconditioner = true;  // multigrid: carry the links to the smoothers and coarse levels
};

// A coefficient between two cells outside the 5-point stencil [m^3/rad / (m^2/s) units of a_f].
struct PressureLink {
  int a = -1, b = -1;
  double coefficient = 0.0;
};

struct PressureSolveReport {
  int iterations = 0;
  double residual = 0.0;  // ||b - A x|| / reference, checked after the solve
  bool converged = false;
};

class PressureSolver {
 public:
  explicit PressureSolver(const PressureSolverSettings& settings);
  ~PressureSolver();
  PressureSolver(PressureSolver&&) noexcept;
  PressureSolver& operator=(PressureSolver&&) noexcept;

  // Fills the matrix from the mesh's face coefficients (interior faces) and the links.
  void set_operator(const FvMesh& mesh, const std::vector<PressureLink>& links = {});
  // Solves A x = b from the initial x. reference > 0 scales the stopping test.
  PressureSolveReport solve(const std::vector<double>& b, std::vector<double>& x, double reference);
  const PressureSolverSettings& settings() const { return settings_; }

  struct Impl;

 private:
  PressureSolverSettings settings_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cosim::flow
