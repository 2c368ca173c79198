// Coarse-grid correction of the elliptic grid equations: the smooth part of
// the error, which the line relaxation reduces slowly and its local residual
// hardly shows, from a Galerkin coarse operator (two-grid method; Briggs,
// Henson & McCormick, A Multigrid Tutorial, 2nd ed., SIAM 2000, ch. 3 and 8).
//
// The fine problem is the Newton linearisation J e = -R of the grid
// equations of rows 1..nj-1: the unknowns are x and y of rows 2..nj-1 (x
// held on the axis) and, in place of the held first row, the wall controls
// p, q of each column (p not on the axis), whose equations are those of row
// 1; the far-field vertices follow row nj - 1 by their projection. The
// coarse space is the bilinear interpolation (in index space) from a tensor
// grid of coarse lines for the positions, the linear one along the wall for
// the controls; the coarse operator is P^T J P, factorised once per build and
// used until the grid has moved enough to be rebuilt (the caller decides).
#pragma once

#include "cosim/grid/structured_grid.hpp"

#include <vector>

namespace cosim::grid {

// Banded LU factorisation with partial pivoting by LAPACK (dgbtrf, dgbtrs
// through LAPACKE): kl sub- and ku super-diagonals, in LAPACK's band storage
// with kl extra rows for the fill of the row interchanges.
class BandLU {
 public:
  void resize(int n, int kl, int ku);
  // Entry (r, c) of the matrix, |r - c| within the band; before factor().
  double& at(int r, int c) { return ab_[static_cast<std::size_t>(c) * ld_ + (kl_ + ku_ + r - c)]; }
  // False when singular; std::logic_error on a NaN in the matrix or its factors.
  bool factor();
  // b: the right-hand side, then the solution; std::logic_error on a NaN in it.
  void solve(double* b) const;
  void archive(StateArchive& a);  // restart (saved or loaded)

 private:
  int n_ = 0, kl_ = 0, ku_ = 0, ld_ = 0;
  std::vector<double> ab_;  // column-major band: the matrix, then its factors
  std::vector<int> pivot_;  // LAPACK's row interchanges (1-based)
};

// Coarse lines in one index direction: their fine indices (increasing) and
// the linear interpolation weights of every fine index between the first and
// the last line.
struct CoarseLines {
  std::vector<int> fine;
  std::vector<int> left;       // per fine index k: coarse K with fine[K] <= k < fine[K + 1]
  std::vector<double> weight;  // weight of line `left`; 1 - weight for left + 1
  void set(std::vector<int> lines);
  int cells() const { return static_cast<int>(fine.size()) - 1; }
  void archive(StateArchive& a);

  // Columns 0..ni (both axis columns are lines) equidistributing `weight`
  // (per fine interval i .. i + 1) about `spacing` to a coarse interval: a
  // uniform spacing for unit weights, closer lines where the weights are larger.
  static CoarseLines columns(const std::vector<double>& weight, int spacing);
  // Rows 1 (held: zero position correction) .. nj - 1: about `spacing` apart,
  // closing to unit spacing at the top (rows nj - 1, nj - 2, nj - 3, then 2,
  // 4, ... apart), where the far-field vertices follow the last row and the
  // smooth error is largest.
  static CoarseLines rows(int nj, int spacing);
};

// Values per vertex of the fine Jacobian: the blocks (equation, unknown) in
// {x, y}^2 of 9-point stencils, entry (equation * 2 + unknown) * 9 + (di + 1)
// * 3 + (dj + 1), then the derivatives of the x and y equations by the
// column's controls: d/dp (x, y), d/dq (x, y).
constexpr int kJacobianSize = 40;

class CoarseCorrection {
 public:
  // jacobian: kJacobianSize values per fine vertex (index i * (nj + 1) + j)
  // of rows 1..nj-1. False (and not ready) when the coarse operator is singular.
  bool build(const StructuredGrid& g, const std::vector<double>& jacobian, CoarseLines columns, CoarseLines rows);
  // Solves for the coarse-grid correction A^-1 P^T (-R) of the residuals rx,
  // ry (per fine vertex); returns its largest component at a coarse vertex
  // relative to the coarse cell size there (0 when not ready).
  double solve(const std::vector<double>& rx, const std::vector<double>& ry);
  // Adds the interpolated correction P e of the last solve, times scale, to
  // g and to the controls p, q.
  void add_to(StructuredGrid& g, std::vector<double>& p, std::vector<double>& q, double scale = 1.0);
  bool ready() const { return ready_; }
  // Restart: the built operator and its factors (saved or loaded).
  void archive(StateArchive& a);

 private:
  // Unknown (i, j, comp) of the fine problem: j = 1 stands for the controls (p, q).
  bool fine_unknown(int i, int j, int comp) const {
    return j >= 1 && j <= nj_ - 1 && (comp == 1 || (i > 0 && i < ni_));
  }
  // Coarse unknowns: J = 0 the controls, J >= 1 the positions on row line J.
  bool coarse_unknown(int I, int comp) const { return comp == 1 || (I > 0 && I < ci_.cells()); }
  int index(int I, int J, int comp) const { return 2 * (I * (cj_.cells() + 1) + J) + comp; }
  void galerkin_product(const StructuredGrid& g, const std::vector<double>& jacobian);

  int ni_ = 0, nj_ = 0;
  CoarseLines ci_, cj_;
  BandLU lu_;
  std::vector<double> rhs_, half_x_, half_y_;  // coarse vector; fine columns x coarse rows (0: controls)
  std::vector<double> size_;                   // coarse cell size per coarse vertex
  std::vector<double> semi_;                   // the operator coarsened along the columns only
  bool ready_ = false;
};

}  // namespace cosim::grid
