// Geometric multigrid on the structured cell grid, used as the preconditioner
// of conjugate gradients for the pressure equation (private to cosim_flow).
//
// Levels coarsen i and j by two (an odd count keeps one single cell at the
// end). The coarse operator is rediscretised from the fine face coefficients:
// a coarse face is two fine faces, with |S| and d both doubled, so
// a_coarse = (a_1 + a_2) / 2. Prolongation is bilinear between coarse cell
// centres (Neumann mirror at the boundary), restriction its transpose, and the
// smoother alternating-direction zebra line Gauss–Seidel (eta lines then xi
// lines, even colour first, before the coarse correction; the reverse after), so one V-cycle is a
// symmetric positive definite preconditioner and copes with the thin wall cells.
// The line systems are factored once per operator.
//
// Links (porous baffles, pressure_solver.hpp) are part of the CG operator
// always; with `links_in_preconditioner` they are also on every level: in the
// diagonal, in the residual, and in the smoother as a term of the line's
// right-hand side gathered from the iterate before each colour of lines
// (block Jacobi for the links, so that a colour's update does not depend on
// the order of its lines and the V-cycle stays symmetric), and summed onto
// the coarse cell pairs (a link has no distance in it, unlike a face
// coefficient, so the coarse link is the sum of its fine ones; links inside
// one coarse cell drop out).
#pragma once

#include "cosim/flow/fv_mesh.hpp"
#include "cosim/flow/pressure_solver.hpp"

#include <Eigen/Dense>

#include <array>

#include <vector>

namespace cosim::flow {

class Multigrid {
 public:
  void set_operator(const FvMesh& mesh, const std::vector<PressureLink>& links = {},
                    bool links_in_preconditioner = true);
  // Runs on compute_threads() threads (cosim/common/threads.hpp): the V-cycle and the
  // operator give identical results on any number; the dot products sum in fixed
  // blocks on more than one, so the CG's iterates then differ in rounding only.
  PressureSolveReport solve_cg(const std::vector<double>& b, std::vector<double>& x, double reference, double tolerance,
                               int max_iterations);
  // One V-cycle from x = 0: z ~ A^-1 r.
  void precondition(const std::vector<double>& r, std::vector<double>& z);
  void apply(const std::vector<double>& x, std::vector<double>& y) const { apply_operator(x, y); }
  int levels() const { return static_cast<int>(levels_.size()); }

  // Lines first, first + 2, ... of one colour that the smoother sweeps
  // together, at most kGroupLines.
  struct LineGroup {
    int first, lines;
  };
  static constexpr int kGroupLines = 8;

  // The hierarchy's levels (public for the smoother's helpers in multigrid.cpp).
  struct Level {
    int ni = 0, nj = 0;
    std::vector<double> axi, aeta, diag;  // xi faces (ni+1)*nj, eta faces ni*(nj+1), cells
    std::vector<double> x, b, r;
    // Thomas factors of the eta lines and the xi lines, both by cell (i * nj + j),
    // factor_ratio's (cosim/common/tridiagonal.hpp): 1 / beta_k, lower_k / beta_k
    // and the back-substitution ratios upper_k / beta_k.
    std::vector<double> j_inv, j_low, j_ratio, i_inv, i_low, i_ratio;
    // Transfer to the next coarser level: the parent of fine line i is i / 2, and
    // near_i[i] the parent line nearer to it on the other side (j likewise).
    std::vector<int> near_i, near_j;
    // The eta lines of each colour as the smoother takes them: groups of four or
    // two and single lines ({i, -1, -1, -1}).
    std::vector<LineGroup> eta_items[2];
    // Links by cell (compressed rows: partners of cell c are link_cell[link_start[c] .. link_start[c+1]]).
    std::vector<int> link_start, link_cell;
    std::vector<double> link_k, link_rhs;
    std::vector<int> linked_cells;  // the cells with at least one link, in index order
    std::vector<int> link_fill;     // set_links' work: the next free entry of each cell
    bool has_links() const { return !link_cell.empty(); }
    double link_diag(int c) const;
    // The sum of k x_partner into link_rhs.
    void gather_links(const std::vector<double>& x);
  };

 private:
  static void set_links(Level& L, const std::vector<PressureLink>& links);
  void build_hierarchy();
  void apply(int level, const std::vector<double>& x, std::vector<double>& y) const;
  void smooth(int level, bool forward);
  static void factor_lines(Level& L);
  void line_j(Level& L, int i);
  static void line_i(Level& L, int j);
  static void xi_block(Level& L, int first, int last);
  static void add_links(const Level& L, const std::vector<double>& x, std::vector<double>& y);
  template <int K>
  void line_j_group(Level& L, int first);
  void eta_lines(Level& L, int colour);
  void xi_lines(Level& L, int colour);
  void vcycle(int level);
  static void restrict_line(const Level& F, const double* r, bool parent, bool near, int coarse_nj, double* b);
  static void prolong_line(const Level& F, const double* x_parent, const double* x_near, int coarse_nj, double* x);

  std::vector<Level> levels_;
  void apply_operator(const std::vector<double>& x, std::vector<double>& y) const;
  Level operator_links_;
  bool links_in_levels_ = true;  // the links of the CG operator (level 0), whether or not the levels carry them
  Eigen::LDLT<Eigen::MatrixXd> coarsest_;
  std::vector<double> cg_r_, cg_z_, cg_p_, cg_q_;
  std::vector<double> dot_blocks_;  // the partial sums of dot() on more than one thread
  double dot(const std::vector<double>& p, const std::vector<double>& q);
};

}  // namespace cosim::flow
