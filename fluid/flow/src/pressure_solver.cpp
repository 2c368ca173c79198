// Pressure equation solve: CG with incomplete Cholesky or with a geometric
// multigrid preconditioner, see pressure_solver.hpp.
#include "cosim/flow/pressure_solver.hpp"

#include "cosim/flow/multigrid.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>

#include <cmath>
#include <stdexcept>
#include <utility>

namespace cosim::flow {

struct PressureSolver::Impl {
  int n = 0;
  Eigen::SparseMatrix<double> A;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>>
      cg_ic;
  bool analysed = false;
  std::vector<std::pair<int, int>> link_pattern;  // the links' cells when the pattern was analysed
  Multigrid mg;
};

PressureSolver::PressureSolver(const PressureSolverSettings& s) : settings_(s), impl_(std::make_unique<Impl>()) {}
PressureSolver::~PressureSolver() = default;
PressureSolver::PressureSolver(PressureSolver&&) noexcept = default;
PressureSolver& PressureSolver::operator=(PressureSolver&&) noexcept = default;

void PressureSolver::set_operator(const FvMesh& m, const std::vector<PressureLink>& links) {
  Impl& s = *impl_;
  const int nc = m.cells();
  if (s.n != nc) s.analysed = false;
  s.n = nc;
  std::vector<std::pair<int, int>> pattern;
  pattern.reserve(links.size());
  for (const PressureLink& l : links) pattern.emplace_back(l.a, l.b);
  if (pattern != s.link_pattern) s.analysed = false, s.link_pattern = std::move(pattern);
  if (settings_.method == PressureMethod::ConjugateGradientMultigrid) {
    s.mg.set_operator(m, links, settings_.links_in_preconditioner);
    return;
  }
  s.triplets.clear();
  s.triplets.reserve(5 * nc);
  std::vector<double> diag(nc, 0.0);
  for (int f = 0; f < m.faces(); ++f) {
    int a = m.minus[f], b = m.plus[f];
    if (a < 0 || b < 0) continue;
    double c = m.normal_coeff[f];
    diag[a] += c, diag[b] += c;
    s.triplets.emplace_back(a, b, -c);
    s.triplets.emplace_back(b, a, -c);
  }
  diag[nc - 1] += diag[nc - 1];  // ties the level: the last cell to zero through a virtual face
  for (const PressureLink& l : links) {
    diag[l.a] += l.coefficient, diag[l.b] += l.coefficient;
    s.triplets.emplace_back(l.a, l.b, -l.coefficient);
    s.triplets.emplace_back(l.b, l.a, -l.coefficient);
  }
  for (int c = 0; c < nc; ++c) s.triplets.emplace_back(c, c, diag[c]);
  s.A.resize(nc, nc);
  s.A.setFromTriplets(s.triplets.begin(), s.triplets.end());
  if (!s.analysed) {
    s.cg_ic.analyzePattern(s.A);
    s.analysed = true;
  }
  s.cg_ic.factorize(s.A);
  if (s.cg_ic.info() != Eigen::Success) throw std::runtime_error("pressure solver: incomplete Cholesky failed");
}

PressureSolveReport PressureSolver::solve(const std::vector<double>& b, std::vector<double>& x, double reference) {
  Impl& s = *impl_;
  PressureSolveReport r;
  if (settings_.method == PressureMethod::ConjugateGradientMultigrid) {
    r = s.mg.solve_cg(b, x, reference, settings_.tolerance, settings_.max_iterations);
    return r;
  }
  Eigen::Map<const Eigen::VectorXd> bb(b.data(), s.n);
  Eigen::Map<Eigen::VectorXd> xx(x.data(), s.n);
  double bnorm = bb.norm();
  if (!(reference > 0)) reference = bnorm > 0 ? bnorm : 1.0;
  Eigen::VectorXd res = bb - s.A * xx;
  if (res.norm() <= settings_.tolerance * reference) {
    r.iterations = 0, r.residual = res.norm() / reference, r.converged = true;
    return r;
  }
  // Eigen stops at ||r|| <= tol ||b||; express our target relative to ||b||.
  s.cg_ic.setTolerance(std::min(1.0, settings_.tolerance * reference / bnorm));
  s.cg_ic.setMaxIterations(settings_.max_iterations);
  Eigen::VectorXd guess = xx;
  xx = s.cg_ic.solveWithGuess(bb, guess);
  r.iterations = static_cast<int>(s.cg_ic.iterations());
  r.residual = (bb - s.A * xx).norm() / reference;
  r.converged = r.residual <= 10 * settings_.tolerance;
  return r;
}

}  // namespace cosim::flow
