// Geometric multigrid V-cycle and preconditioned CG, see multigrid.hpp.
#include "multigrid.hpp"

#include <algorithm>
#include <cmath>

namespace cosim::flow {

void Multigrid::set_operator(const FvMesh& m) {
  bool same = !levels_.empty() && levels_[0].ni == m.ni && levels_[0].nj == m.nj;
  if (!same) levels_.assign(1, Level{});
  Level& L = levels_[0];
  L.ni = m.ni, L.nj = m.nj;
  const int nc = m.cells();
  L.axi.assign((m.ni + 1) * m.nj, 0.0), L.aeta.assign(m.ni * (m.nj + 1), 0.0), L.diag.assign(nc, 0.0);
  for (int f = 0; f < m.faces(); ++f) {
    int a = m.minus[f], b = m.plus[f];
    if (a < 0 || b < 0) continue;
    double c = m.normal_coeff[f];
    if (f < m.nxi()) L.axi[f] = c;
    else L.aeta[f - m.nxi()] = c;
    L.diag[a] += c, L.diag[b] += c;
  }
  L.diag[nc - 1] *= 2;  // the same level tie as the IC path
  build_hierarchy();
}

void Multigrid::build_hierarchy() {
  levels_.resize(1);
  for (;;) {
    const Level& F = levels_.back();
    if (F.ni * F.nj <= 256 || F.ni < 4 || F.nj < 4) break;
    Level C;
    C.ni = (F.ni + 1) / 2, C.nj = (F.nj + 1) / 2;
    C.axi.assign((C.ni + 1) * C.nj, 0.0), C.aeta.assign(C.ni * (C.nj + 1), 0.0), C.diag.assign(C.ni * C.nj, 0.0);
    for (int I = 1; I < C.ni; ++I)
      for (int J = 0; J < C.nj; ++J)
        for (int j = 2 * J; j < std::min(2 * J + 2, F.nj); ++j) C.axi[I * C.nj + J] += 0.5 * F.axi[2 * I * F.nj + j];
    for (int I = 0; I < C.ni; ++I)
      for (int J = 1; J < C.nj; ++J)
        for (int i = 2 * I; i < std::min(2 * I + 2, F.ni); ++i)
          C.aeta[I * (C.nj + 1) + J] += 0.5 * F.aeta[i * (F.nj + 1) + 2 * J];
    for (int I = 0; I < C.ni; ++I)
      for (int J = 0; J < C.nj; ++J)
        C.diag[I * C.nj + J] = C.axi[I * C.nj + J] + C.axi[(I + 1) * C.nj + J] + C.aeta[I * (C.nj + 1) + J] +
                               C.aeta[I * (C.nj + 1) + J + 1];
    // Carry the level tie: half the fine cell's extra diagonal.
    const int fl = F.ni * F.nj - 1;
    double fine_faces = F.axi[(F.ni - 1) * F.nj + F.nj - 1] + F.axi[F.ni * F.nj + F.nj - 1] +
                        F.aeta[(F.ni - 1) * (F.nj + 1) + F.nj - 1] + F.aeta[(F.ni - 1) * (F.nj + 1) + F.nj];
    C.diag.back() += 0.5 * (F.diag[fl] - fine_faces);
    levels_.push_back(std::move(C));
  }
  for (std::size_t k = 0; k < levels_.size(); ++k) {
    Level& L = levels_[k];
    int n = L.ni * L.nj;
    L.x.assign(n, 0), L.b.assign(n, 0), L.r.assign(n, 0);
    factor_lines(L);
    if (k + 1 < levels_.size()) {  // the nearer neighbour of each fine line's parent (mirrored at the ends)
      const Level& C = levels_[k + 1];
      L.near_i.resize(L.ni), L.near_j.resize(L.nj);
      for (int i = 0; i < L.ni; ++i) L.near_i[i] = std::clamp(i / 2 + (i % 2 == 0 ? -1 : 1), 0, C.ni - 1);
      for (int j = 0; j < L.nj; ++j) L.near_j[j] = std::clamp(j / 2 + (j % 2 == 0 ? -1 : 1), 0, C.nj - 1);
    }
  }
  const Level& C = levels_.back();
  const int n = C.ni * C.nj;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < C.ni; ++i)
    for (int j = 0; j < C.nj; ++j) {
      int c = i * C.nj + j;
      A(c, c) = C.diag[c];
      if (i > 0) A(c, c - C.nj) = -C.axi[i * C.nj + j];
      if (i < C.ni - 1) A(c, c + C.nj) = -C.axi[(i + 1) * C.nj + j];
      if (j > 0) A(c, c - 1) = -C.aeta[i * (C.nj + 1) + j];
      if (j < C.nj - 1) A(c, c + 1) = -C.aeta[i * (C.nj + 1) + j + 1];
    }
  coarsest_.compute(A);
}

void Multigrid::apply(int level, const std::vector<double>& x, std::vector<double>& y) const {
  const Level& L = levels_[level];
  const int ni = L.ni, nj = L.nj;
  y.resize(ni * nj);
  // Row by row, the neighbours' terms in the order W, E, S, N for every cell.
  for (int i = 0; i < ni; ++i) {
    const int o = i * nj;
    const double* xc = x.data() + o;
    const double* d = L.diag.data() + o;
    const double* a_west = L.axi.data() + o;
    const double* a_east = L.axi.data() + o + nj;
    const double* a_eta = L.aeta.data() + i * (nj + 1);
    const double* west = i > 0 ? xc - nj : nullptr;
    const double* east = i < ni - 1 ? xc + nj : nullptr;
    double* yc = y.data() + o;
    for (int j = 0; j < nj; ++j) {
      double s = d[j] * xc[j];
      if (west) s -= a_west[j] * west[j];
      if (east) s -= a_east[j] * east[j];
      if (j > 0) s -= a_eta[j] * xc[j - 1];
      if (j < nj - 1) s -= a_eta[j + 1] * xc[j + 1];
      yc[j] = s;
    }
  }
}

// Thomas factors of the line systems diag x_k - lower_k x_(k-1) - upper_k x_(k+1):
// the operator is fixed for a whole pressure solve, so the elimination chain is
// factored once per operator and every smoothing sweep only multiplies and adds.
static void factor_line(int n, const double* diag, const double* lower, const double* upper, double* inv_beta,
                        double* lower_over_beta, double* back) {
  double beta = diag[0];
  inv_beta[0] = 1.0 / beta, lower_over_beta[0] = 0.0, back[0] = 0.0;
  for (int k = 1; k < n; ++k) {
    back[k] = -upper[k - 1] / beta;
    beta = diag[k] + lower[k] * back[k];
    inv_beta[k] = 1.0 / beta;
    lower_over_beta[k] = lower[k] * inv_beta[k];
  }
}

void Multigrid::factor_lines(Level& L) {
  const int ni = L.ni, nj = L.nj, n = ni * nj;
  L.j_inv.assign(n, 0), L.j_low.assign(n, 0), L.j_back.assign(n, 0);
  L.i_inv.assign(n, 0), L.i_low.assign(n, 0), L.i_back.assign(n, 0);
  std::vector<double> d(std::max(ni, nj)), lo(d.size()), up(d.size());
  for (int i = 0; i < ni; ++i) {  // eta lines: cells (i, 0..nj-1), coupled through eta faces
    for (int j = 0; j < nj; ++j) {
      d[j] = L.diag[i * nj + j];
      lo[j] = j > 0 ? L.aeta[i * (nj + 1) + j] : 0.0;
      up[j] = j < nj - 1 ? L.aeta[i * (nj + 1) + j + 1] : 0.0;
    }
    int o = i * nj;
    factor_line(nj, d.data(), lo.data(), up.data(), &L.j_inv[o], &L.j_low[o], &L.j_back[o]);
  }
  for (int j = 0; j < nj; ++j) {  // xi lines: cells (0..ni-1, j), coupled through xi faces
    for (int i = 0; i < ni; ++i) {
      d[i] = L.diag[i * nj + j];
      lo[i] = i > 0 ? L.axi[i * nj + j] : 0.0;
      up[i] = i < ni - 1 ? L.axi[(i + 1) * nj + j] : 0.0;
    }
    int o = j * ni;
    factor_line(ni, d.data(), lo.data(), up.data(), &L.i_inv[o], &L.i_low[o], &L.i_back[o]);
  }
}

// Line Gauss-Seidel on eta line i: the xi neighbours (lines i -+ 1) are the
// latest iterate, the line itself is solved exactly, in place. Lines of one
// colour (zebra) are independent, so two are swept together: the two
// elimination chains overlap instead of waiting on each other.
void Multigrid::line_j(Level& L, int i) {
  const int nj = L.nj, ni = L.ni, o = i * nj;
  double* x = L.x.data() + o;
  const double* b = L.b.data() + o;
  const double* west = i > 0 ? x - nj : nullptr;
  const double* east = i < ni - 1 ? x + nj : nullptr;
  const double* a_west = L.axi.data() + o;
  const double* a_east = L.axi.data() + o + nj;
  const double *inv = &L.j_inv[o], *low = &L.j_low[o], *back = &L.j_back[o];
  double y = 0;
  for (int j = 0; j < nj; ++j) {
    double s = b[j];
    if (west) s += a_west[j] * west[j];
    if (east) s += a_east[j] * east[j];
    y = s * inv[j] + low[j] * y;
    x[j] = y;
  }
  for (int j = nj - 2; j >= 0; --j) x[j] -= back[j + 1] * x[j + 1];
}

// Two interior eta lines i and k of the same colour (0 < i, k < ni - 1).
void Multigrid::line_j_pair(Level& L, int i, int k) {
  const int nj = L.nj, oi = i * nj, ok = k * nj;
  double *xi = L.x.data() + oi, *xk = L.x.data() + ok;
  const double *bi = L.b.data() + oi, *bk = L.b.data() + ok;
  const double *ai = L.axi.data() + oi, *ak = L.axi.data() + ok;
  const double *inv_i = &L.j_inv[oi], *low_i = &L.j_low[oi], *back_i = &L.j_back[oi];
  const double *inv_k = &L.j_inv[ok], *low_k = &L.j_low[ok], *back_k = &L.j_back[ok];
  double yi = 0, yk = 0;
  for (int j = 0; j < nj; ++j) {
    double si = bi[j] + ai[j] * xi[j - nj] + ai[j + nj] * xi[j + nj];
    double sk = bk[j] + ak[j] * xk[j - nj] + ak[j + nj] * xk[j + nj];
    yi = si * inv_i[j] + low_i[j] * yi, yk = sk * inv_k[j] + low_k[j] * yk;
    xi[j] = yi, xk[j] = yk;
  }
  for (int j = nj - 2; j >= 0; --j) xi[j] -= back_i[j + 1] * xi[j + 1], xk[j] -= back_k[j + 1] * xk[j + 1];
}

// The same on xi line j (stride nj in the cell numbering).
void Multigrid::line_i(Level& L, int j) {
  const int nj = L.nj, ni = L.ni;
  double* x = L.x.data();
  const double* b = L.b.data();
  const double *inv = &L.i_inv[j * ni], *low = &L.i_low[j * ni], *back = &L.i_back[j * ni];
  const bool south = j > 0, north = j < nj - 1;
  double y = 0;
  for (int i = 0; i < ni; ++i) {
    int c = i * nj + j;
    double s = b[c];
    if (south) s += L.aeta[i * (nj + 1) + j] * x[c - 1];
    if (north) s += L.aeta[i * (nj + 1) + j + 1] * x[c + 1];
    y = s * inv[i] + low[i] * y;
    x[c] = y;
  }
  for (int i = ni - 2; i >= 0; --i) x[i * nj + j] -= back[i + 1] * x[(i + 1) * nj + j];
}

// Two interior xi lines j and k of the same colour (0 < j, k < nj - 1).
void Multigrid::line_i_pair(Level& L, int j, int k) {
  const int nj = L.nj, ni = L.ni;
  double* x = L.x.data();
  const double* b = L.b.data();
  const double *inv_j = &L.i_inv[j * ni], *low_j = &L.i_low[j * ni], *back_j = &L.i_back[j * ni];
  const double *inv_k = &L.i_inv[k * ni], *low_k = &L.i_low[k * ni], *back_k = &L.i_back[k * ni];
  double yj = 0, yk = 0;
  for (int i = 0; i < ni; ++i) {
    const int cj = i * nj + j, ck = i * nj + k;
    const double* a = L.aeta.data() + i * (nj + 1);
    double sj = b[cj] + a[j] * x[cj - 1] + a[j + 1] * x[cj + 1];
    double sk = b[ck] + a[k] * x[ck - 1] + a[k + 1] * x[ck + 1];
    yj = sj * inv_j[i] + low_j[i] * yj, yk = sk * inv_k[i] + low_k[i] * yk;
    x[cj] = yj, x[ck] = yk;
  }
  for (int i = ni - 2; i >= 0; --i) {
    x[i * nj + j] -= back_j[i + 1] * x[(i + 1) * nj + j];
    x[i * nj + k] -= back_k[i + 1] * x[(i + 1) * nj + k];
  }
}

// Lines colour, colour + 2, ... of `count`: interior ones in pairs, the end
// lines (one neighbour only) alone.
template <class Single, class Pair>
static void sweep_colour(int count, int colour, Single single, Pair pair) {
  int k = colour;
  while (k < count) {
    if (k > 0 && k + 2 < count - 1) {
      pair(k, k + 2);
      k += 4;
    } else {
      single(k);
      k += 2;
    }
  }
}

void Multigrid::eta_lines(Level& L, int colour) {
  sweep_colour(L.ni, colour, [&](int i) { line_j(L, i); }, [&](int i, int k) { line_j_pair(L, i, k); });
}

void Multigrid::xi_lines(Level& L, int colour) {
  sweep_colour(L.nj, colour, [&](int j) { line_i(L, j); }, [&](int j, int k) { line_i_pair(L, j, k); });
}

// Zebra line Gauss-Seidel: eta lines (even, odd colour), then xi lines; the
// post-smoother runs the same blocks in reverse order, which keeps the V-cycle
// symmetric.
void Multigrid::smooth(int level, bool forward) {
  Level& L = levels_[level];
  if (forward) {
    eta_lines(L, 0), eta_lines(L, 1);
    xi_lines(L, 0), xi_lines(L, 1);
  } else {
    xi_lines(L, 1), xi_lines(L, 0);
    eta_lines(L, 1), eta_lines(L, 0);
  }
}

void Multigrid::vcycle(int level) {
  Level& F = levels_[level];
  if (level + 1 == static_cast<int>(levels_.size())) {
    Eigen::Map<const Eigen::VectorXd> b(F.b.data(), F.b.size());
    Eigen::Map<Eigen::VectorXd>(F.x.data(), F.x.size()) = coarsest_.solve(b);
    return;
  }
  smooth(level, true);
  apply(level, F.x, F.r);
  for (std::size_t c = 0; c < F.r.size(); ++c) F.r[c] = F.b[c] - F.r[c];
  Level& C = levels_[level + 1];
  // Bilinear weights of fine cell (i, j): 9/16 on its parent (I, J), 3/16 on
  // the parents (I2, J) and (I, J2) nearer to it, 1/16 on (I2, J2).
  constexpr double w_parent = 9.0 / 16, w_side = 3.0 / 16, w_corner = 1.0 / 16;
  std::fill(C.b.begin(), C.b.end(), 0.0);
  for (int i = 0; i < F.ni; ++i) {
    double* b_parent = C.b.data() + (i / 2) * C.nj;
    double* b_near = C.b.data() + F.near_i[i] * C.nj;
    const double* r = F.r.data() + i * F.nj;
    for (int j = 0; j < F.nj; ++j) {
      const int J = j / 2, J2 = F.near_j[j];
      b_parent[J] += w_parent * r[j], b_near[J] += w_side * r[j], b_parent[J2] += w_side * r[j];
      b_near[J2] += w_corner * r[j];
    }
  }
  std::fill(C.x.begin(), C.x.end(), 0.0);
  vcycle(level + 1);
  for (int i = 0; i < F.ni; ++i) {
    const double* x_parent = C.x.data() + (i / 2) * C.nj;
    const double* x_near = C.x.data() + F.near_i[i] * C.nj;
    double* x = F.x.data() + i * F.nj;
    for (int j = 0; j < F.nj; ++j) {
      const int J = j / 2, J2 = F.near_j[j];
      double e = 0;
      e += w_parent * x_parent[J], e += w_side * x_near[J], e += w_side * x_parent[J2], e += w_corner * x_near[J2];
      x[j] += e;
    }
  }
  smooth(level, false);
}

void Multigrid::precondition(const std::vector<double>& r, std::vector<double>& z) {
  Level& L = levels_[0];
  L.b = r;
  std::fill(L.x.begin(), L.x.end(), 0.0);
  vcycle(0);
  z = L.x;
}

PressureSolveReport Multigrid::solve_cg(const std::vector<double>& b, std::vector<double>& x, double reference,
                                        double tolerance, int max_iterations) {
  const std::size_t n = b.size();
  PressureSolveReport rep;
  auto dot = [n](const std::vector<double>& p, const std::vector<double>& q) {
    double s = 0;
    for (std::size_t k = 0; k < n; ++k) s += p[k] * q[k];
    return s;
  };
  if (!(reference > 0)) reference = std::max(std::sqrt(dot(b, b)), 1e-300);
  apply(0, x, cg_r_);
  for (std::size_t k = 0; k < n; ++k) cg_r_[k] = b[k] - cg_r_[k];
  double target = tolerance * reference;
  double rnorm = std::sqrt(dot(cg_r_, cg_r_));
  int it = 0;
  if (rnorm > target) {
    precondition(cg_r_, cg_z_);
    cg_p_ = cg_z_;
    double rz = dot(cg_r_, cg_z_);
    for (it = 1; it <= max_iterations; ++it) {
      apply(0, cg_p_, cg_q_);
      double alpha = rz / dot(cg_p_, cg_q_);
      for (std::size_t k = 0; k < n; ++k) x[k] += alpha * cg_p_[k], cg_r_[k] -= alpha * cg_q_[k];
      rnorm = std::sqrt(dot(cg_r_, cg_r_));
      if (rnorm <= target) break;
      precondition(cg_r_, cg_z_);
      double rz_new = dot(cg_r_, cg_z_);
      double beta = rz_new / rz;
      rz = rz_new;
      for (std::size_t k = 0; k < n; ++k) cg_p_[k] = cg_z_[k] + beta * cg_p_[k];
    }
    it = std::min(it, max_iterations);
  }
  // The residual check of every step: recomputed, not the recursive one.
  apply(0, x, cg_q_);
  double true_r = 0;
  for (std::size_t k = 0; k < n; ++k) true_r += (b[k] - cg_q_[k]) * (b[k] - cg_q_[k]);
  rep.iterations = it;
  rep.residual = std::sqrt(true_r) / reference;
  rep.converged = rep.residual <= 10 * tolerance;
  return rep;
}

}  // namespace cosim::flow
