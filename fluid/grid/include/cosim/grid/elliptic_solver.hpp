// Elliptic (Poisson) grid generation on the C-grid.
//
// Thompson, Thames & Mastin (J. Comput. Phys. 15, 299, 1974) invert
// xi_xx + xi_yy = P, eta_xx + eta_yy = Q to the quasi-linear system, for x and y,
//   alpha x_xixi - 2 beta x_xieta + gamma x_etaeta = -J^2 (P x_xi + Q x_eta),
//   alpha = x_eta^2 + y_eta^2, beta = x_xi x_eta + y_xi y_eta, gamma = x_xi^2 + y_xi^2.
// The control functions are written in the scaled form of Thomas & Middlecoff
// (AIAA J. 18, 652, 1980), J^2 P = alpha phi, J^2 Q = gamma psi:
//   alpha (x_xixi + phi x_xi) - 2 beta x_xieta + gamma (x_etaeta + psi x_eta) = 0,
// with phi(i, j) = p(i) exp(-a j), psi(i, j) = -ln r_i + q(i) exp(-a j):
// -ln r_i the geometric stretching from the first cell to the far field along
// eta line i, p and q the wall controls of Sorenson (NASA TM-81198, 1980). The
// first vertex off the wall is held at height d on the wall normal (the
// spacing and orthogonality conditions) and p(i), q(i) are the unknowns that
// satisfy the equations of that first row: each eta-line solve solves for
// them with the line's vertices (docs/grid.md).
//
// Discretisation: second-order central differences, unit computational
// spacing. Iteration: line SOR with implicit eta lines and xi lines,
// alternating sweep direction; the axis columns are solved for y with the
// mirror condition x(-1, j) = -x(1, j), y(-1, j) = y(1, j), so the grid lines
// meet the axis at right angles and the vertices slide along it; a
// coarse-grid correction (coarse_correction.hpp) removes and measures the
// smooth error the line relaxation leaves.
#pragma once

#include "cosim/grid/coarse_correction.hpp"
#include "cosim/grid/grid_settings.hpp"
#include "cosim/grid/structured_grid.hpp"

#include <vector>

namespace cosim::grid {

// The adaptive part of the control functions, one value per wall vertex.
struct WallControl {
  std::vector<double> p, q;
  void reset(int ni) { p.assign(ni + 1, 0.0), q.assign(ni + 1, 0.0); }
};

struct SolveReport {
  int iterations = 0;  // line-SOR sweeps
  bool converged = false;
  double residual = 0.0;       // max |residual| / (2 (alpha + gamma)) / local cell size
  double wall_mismatch = 0.0;  // max over the wall of |h - d| / d and |tangential offset| / d
  double smooth_error = 0.0;   // max coarse-grid correction / coarse cell size
};

struct SolverOptions {
  double first_cell = 0.01;
  double decay = 0.3;        // b of q
  double angle_decay = 0.3;  // a of p
  double relaxation = 1.2;
  double tolerance = 1e-6;
  static SolverOptions from(const GridSettings& s);
};

// What a sweep needs that depends on the boundaries only.
struct SolverBackground {
  std::vector<double> psi_line;        // -ln r_i per column i
  std::vector<double> tx, ty, aspect;  // unit wall tangent, |x_xi| / d
  std::vector<double> decay, decay_p;  // exp(-b j) of q and exp(-a j) of p
};

// Solves for the interior and axis vertices of a grid with its wall,
// far-field circle and axis-end vertices held; starts from the grid and the
// controls as given (warm start) and stops when converged (residual, wall
// conditions and smooth error within the tolerance) or after max_iterations
// sweeps. Keeps between solves what depends only slowly on the grid (the
// factorised coarse operator, the stretching ratios as Newton starts), so
// the result depends on the sequence of solves; deterministic, and a copy
// continues exactly as the original.
class EllipticSolver {
 public:
  SolveReport solve(StructuredGrid& g, WallControl& c, const SolverOptions& o, int max_iterations);

  // Coarse operators built so far (each a Jacobian, a Galerkin product and a
  // factorisation).
  int coarse_builds() const { return coarse_builds_; }
  // Restart: what one solve leaves to the next (saved or loaded).
  void archive(StateArchive& a);

 private:
  void make_background(const StructuredGrid& g, const SolverOptions& o);
  double measure(StructuredGrid& g, WallControl& c);  // residual pass (no change); stores the residuals
  double sweep(StructuredGrid& g, WallControl& c, double omega, bool forward);
  bool coarse_is_stale(const StructuredGrid& g, const SolverOptions& o) const;
  void build_coarse(const StructuredGrid& g, const WallControl& c);

  SolverBackground bg_;
  std::vector<double> log_ratio_;      // the last stretching ratios (log), Newton starts
  std::vector<double> line_, line_y_;  // the systems of one line (12 vectors; the xi lines' y: 5)
  std::vector<double> rx_, ry_;        // residuals of the last measure, per vertex
  std::vector<double> jacobian_;       // kJacobianSize per vertex, during a coarse build
  CoarseCorrection coarse_;
  std::vector<double> coarse_wall_x_, coarse_wall_y_;  // wall at the coarse build, relative to the far-field centre
  int sweeps_since_build_ = 0;
  int coarse_builds_ = 0;
};

// A single solve by a fresh solver.
SolveReport solve_elliptic(StructuredGrid& g, WallControl& c, const SolverOptions& o, int max_iterations);

}  // namespace cosim::grid
