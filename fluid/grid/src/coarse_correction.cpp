#include "cosim/grid/coarse_correction.hpp"

#include <lapacke.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cosim::grid {

void BandLU::resize(int n, int kl, int ku) {
  n_ = n, kl_ = kl, ku_ = ku, ld_ = 2 * kl + ku + 1;
  ab_.assign(static_cast<std::size_t>(n) * ld_, 0.0);
  pivot_.assign(n, 0);
}

// LAPACKE's dgbtrf and dgbtrs scan their whole input for NaN on every call
// (LAPACKE_dgb_nancheck); the _work calls do the same arithmetic without it.
// The same errors come from the scans here instead: of the matrix and of its
// factors (dgbtrs would scan those on every solve) once per factorisation,
// and of the right-hand side (its length only) per solve.
namespace {

bool has_nan(const std::vector<double>& v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return std::isnan(x); });
}

}  // namespace

bool BandLU::factor() {
  if (has_nan(ab_)) throw std::logic_error("BandLU: the matrix to factor has a NaN entry");
  const lapack_int info = LAPACKE_dgbtrf_work(LAPACK_COL_MAJOR, n_, n_, kl_, ku_, ab_.data(), ld_, pivot_.data());
  if (info < 0) throw std::logic_error("BandLU: LAPACKE_dgbtrf rejected argument " + std::to_string(-info));
  if (info > 0) return false;  // U(info, info) is exactly zero
  if (has_nan(ab_)) throw std::logic_error("BandLU: the factors have a NaN entry (the matrix an infinite one)");
  return true;
}

void BandLU::solve(double* b) const {
  for (int k = 0; k < n_; ++k)
    if (std::isnan(b[k])) throw std::logic_error("BandLU: the right-hand side is NaN at row " + std::to_string(k));
  const lapack_int info =
      LAPACKE_dgbtrs_work(LAPACK_COL_MAJOR, 'N', n_, kl_, ku_, 1, ab_.data(), ld_, pivot_.data(), b, n_);
  if (info != 0) throw std::logic_error("BandLU: LAPACKE_dgbtrs rejected argument " + std::to_string(-info));
}

void CoarseLines::set(std::vector<int> lines) {
  fine = std::move(lines);
  const int n = cells();
  left.assign(fine.back() + 1, 0);
  weight.assign(fine.back() + 1, 0.0);
  int K = 0;
  for (int k = fine.front(); k <= fine.back(); ++k) {
    while (K + 1 < n && fine[K + 1] <= k) ++K;
    left[k] = K;
    weight[k] = static_cast<double>(fine[K + 1] - k) / (fine[K + 1] - fine[K]);
  }
}

CoarseLines CoarseLines::columns(const std::vector<double>& weight, int spacing) {
  const int ni = static_cast<int>(weight.size());
  std::vector<double> total(ni + 1, 0.0);
  for (int i = 0; i < ni; ++i) total[i + 1] = total[i] + weight[i];
  const int n = std::max(1, static_cast<int>(std::lround(total[ni] / std::max(1, spacing))));
  std::vector<int> v = {0};
  int k = 0;
  for (int K = 1; K < n; ++K) {
    const double target = total[ni] * K / n;
    while (k < ni && total[k + 1] <= target) ++k;
    const int line = (k < ni && target - total[k] > total[k + 1] - target) ? k + 1 : k;
    if (line > v.back() && line < ni) v.push_back(line);
  }
  v.push_back(ni);
  CoarseLines c;
  c.set(std::move(v));
  return c;
}

CoarseLines CoarseLines::rows(int nj, int spacing) {
  std::vector<int> down = {nj - 1};
  int step = 1;
  for (int n = 0;; ++n) {
    step = n < 2 ? 1 : std::min(std::max(1, spacing), 2 * step);
    const int next = down.back() - step;
    if (next <= 1 + step / 2) break;
    down.push_back(next);
  }
  down.push_back(1);
  CoarseLines c;
  c.set(std::vector<int>(down.rbegin(), down.rend()));
  return c;
}

// P^T J P in two passes, P being the product of the interpolations along
// the rows and across the columns: first each fine column's stencils are
// coarsened in j (equations tested and unknowns interpolated along the
// column), then the semi-coarse stencils across the columns. Per semi-coarse
// point (column i, coarse row J): 36 couplings (equation, unknown, di, dJ)
// to the positions, 4 to the column's controls. J = 0 holds the control
// equations (fine row 1), which reach the positions of coarse row 1 only.
void CoarseCorrection::galerkin_product(const StructuredGrid& g, const std::vector<double>& jacobian) {
  const int Nj = cj_.cells();
  const std::size_t H = static_cast<std::size_t>(Nj) + 1;
  semi_.assign(static_cast<std::size_t>(ni_ + 1) * H * 40, 0.0);
  auto axis = [&](int i) { return i == 0 || i == ni_; };
  for (int i = 0; i <= ni_; ++i)
    for (int j = 1; j <= nj_ - 1; ++j) {
      const double* s = &jacobian[kJacobianSize * g.at(i, j)];
      int eq_row[2];
      double eq_w[2];
      int rows = 0;
      if (j == 1) {
        eq_row[rows] = 0, eq_w[rows++] = 1.0;
      } else {
        const int K = cj_.left[j];
        if (K >= 1 && cj_.weight[j] != 0.0) eq_row[rows] = K, eq_w[rows++] = cj_.weight[j];
        if (cj_.weight[j] != 1.0) eq_row[rows] = K + 1, eq_w[rows++] = 1.0 - cj_.weight[j];
      }
      for (int r = 0; r < rows; ++r) {
        const int J = eq_row[r];
        const double wj = eq_w[r];
        double* t = &semi_[(i * H + J) * 40];
        for (int ce = 0; ce < 2; ++ce) {
          if (ce == 0 && axis(i)) continue;  // no x equation on the axis
          for (int cu = 0; cu < 2; ++cu) {
            for (int di = -1; di <= 1; ++di) {
              const int gi = i + di;
              if (gi < 0 || gi > ni_ || (cu == 0 && axis(gi))) continue;
              for (int dj = -1; dj <= 1; ++dj) {
                const double sv = s[(ce * 2 + cu) * 9 + (di + 1) * 3 + (dj + 1)];
                const int gj = j + dj;
                if (sv == 0.0 || gj < 2 || gj > nj_ - 1) continue;
                const int M0 = cj_.left[gj];
                const double vm[2] = {cj_.weight[gj], 1.0 - cj_.weight[gj]};
                for (int d = 0; d < 2; ++d)
                  if (vm[d] != 0.0 && M0 + d >= 1)
                    t[((ce * 2 + cu) * 3 + (di + 1)) * 3 + (M0 + d - J + 1)] += wj * sv * vm[d];
              }
            }
            const double sc = s[36 + 2 * cu + ce];
            if (sc != 0.0 && !(cu == 0 && axis(i))) t[36 + ce * 2 + cu] += wj * sc;
          }
        }
      }
    }
  for (int i = 0; i <= ni_; ++i) {
    const int I0 = ci_.left[i];
    const double wi[2] = {ci_.weight[i], 1.0 - ci_.weight[i]};
    for (int a = 0; a < 2; ++a) {
      const int I = I0 + a;
      if (wi[a] == 0.0) continue;
      for (int J = 0; J <= Nj; ++J) {
        const double* t = &semi_[(i * H + J) * 40];
        for (int ce = 0; ce < 2; ++ce) {
          if (!coarse_unknown(I, ce)) continue;
          const int row = index(I, J, ce);
          for (int cu = 0; cu < 2; ++cu) {
            for (int di = -1; di <= 1; ++di) {
              const int gi = i + di;
              if (gi < 0 || gi > ni_) continue;
              const int L0 = ci_.left[gi];
              const double wl[2] = {ci_.weight[gi], 1.0 - ci_.weight[gi]};
              for (int dM = -1; dM <= 1; ++dM) {
                const double v = t[((ce * 2 + cu) * 3 + (di + 1)) * 3 + (dM + 1)];
                const int M = J + dM;
                if (v == 0.0 || M < 1 || M > Nj) continue;
                for (int c = 0; c < 2; ++c)
                  if (wl[c] != 0.0 && coarse_unknown(L0 + c, cu))
                    lu_.at(row, index(L0 + c, M, cu)) += wi[a] * v * wl[c];
              }
            }
            const double v = t[36 + ce * 2 + cu];
            if (v == 0.0) continue;
            for (int c = 0; c < 2; ++c)
              if (wi[c] != 0.0 && coarse_unknown(I0 + c, cu)) lu_.at(row, index(I0 + c, 0, cu)) += wi[a] * v * wi[c];
          }
        }
      }
    }
  }
}

bool CoarseCorrection::build(const StructuredGrid& g, const std::vector<double>& jacobian, CoarseLines columns,
                             CoarseLines rows) {
  ni_ = g.ni, nj_ = g.nj;
  ci_ = std::move(columns), cj_ = std::move(rows);
  ready_ = false;
  const int Ni = ci_.cells(), Nj = cj_.cells();
  if (Ni < 2 || Nj < 1) return false;
  // The band: positions couple to the next column's (2 Nj + 5 apart), the
  // position equations up to coarse row Jc to the controls of the column
  // before (2 Nj + 2 Jc + 3 apart), Jc the coarse row above the last fine
  // row with a control derivative.
  int last_controlled = 0;
  for (int i = 0; i <= ni_; ++i)
    for (int j = 1; j <= nj_ - 1; ++j) {
      const double* s = &jacobian[kJacobianSize * g.at(i, j)];
      if (s[36] != 0.0 || s[37] != 0.0 || s[38] != 0.0 || s[39] != 0.0) last_controlled = std::max(last_controlled, j);
    }
  const int Jc = last_controlled <= 1 ? 0 : std::min(Nj, cj_.left[last_controlled] + 1);
  const int n = 2 * (Ni + 1) * (Nj + 1), band = std::max(2 * Nj + 5, 2 * Nj + 2 * Jc + 3);
  lu_.resize(n, band, band);
  rhs_.assign(n, 0.0);
  half_x_.assign(static_cast<std::size_t>(ni_ + 1) * (Nj + 1), 0.0);
  half_y_.assign(half_x_.size(), 0.0);
  galerkin_product(g, jacobian);
  for (int I : {0, Ni})  // x and p held on the axis
    for (int J = 0; J <= Nj; ++J) lu_.at(index(I, J, 0), index(I, J, 0)) = 1.0;
  // Coarse cell size: the shortest distance to a neighbouring coarse vertex.
  size_.assign(static_cast<std::size_t>(Ni + 1) * (Nj + 1), 0.0);
  for (int I = 0; I <= Ni; ++I)
    for (int J = 1; J <= Nj; ++J) {
      const int i = ci_.fine[I], j = cj_.fine[J];
      double h = INFINITY;
      auto to = [&](int a, int b) { h = std::min(h, std::hypot(g.X(a, b) - g.X(i, j), g.Y(a, b) - g.Y(i, j))); };
      if (I > 0) to(ci_.fine[I - 1], j);
      if (I < Ni) to(ci_.fine[I + 1], j);
      to(i, cj_.fine[J - 1]);
      if (J < Nj) to(i, cj_.fine[J + 1]);
      size_[I * (Nj + 1) + J] = h;
    }
  ready_ = lu_.factor();
  std::vector<double>().swap(semi_);  // not kept: a grid's copies (checkpoints) need only the factors
  return ready_;
}

double CoarseCorrection::solve(const std::vector<double>& rx, const std::vector<double>& ry) {
  if (!ready_) return 0.0;
  const int Ni = ci_.cells(), Nj = cj_.cells();
  const std::size_t J1 = static_cast<std::size_t>(nj_) + 1, H = static_cast<std::size_t>(Nj) + 1;
  // Restriction P^T (-R): along the rows of each column (row 1 to the control
  // equations), then across the columns.
  std::fill(half_x_.begin(), half_x_.end(), 0.0);
  std::fill(half_y_.begin(), half_y_.end(), 0.0);
  for (int i = 0; i <= ni_; ++i) {
    double* hx = half_x_.data() + i * H;
    double* hy = half_y_.data() + i * H;
    const double* px = &rx[i * J1];
    const double* py = &ry[i * J1];
    hx[0] = -px[1], hy[0] = -py[1];
    for (int K = 0; K < Nj; ++K) {  // rows fine[K] + 1 .. fine[K + 1] to lines K (0: none) and K + 1
      const int lo = cj_.fine[K], hi = cj_.fine[K + 1];
      const double* w = cj_.weight.data();
      double lx = 0.0, ly = 0.0, ux = px[hi], uy = py[hi];  // row hi is on line K + 1
      for (int j = lo + 1; j < hi; ++j) {
        lx += w[j] * px[j], ly += w[j] * py[j];
        ux += (1.0 - w[j]) * px[j], uy += (1.0 - w[j]) * py[j];
      }
      if (K >= 1) hx[K] -= lx, hy[K] -= ly;
      hx[K + 1] -= ux, hy[K + 1] -= uy;
    }
  }
  std::fill(rhs_.begin(), rhs_.end(), 0.0);
  for (int i = 0; i <= ni_; ++i) {
    const int I0 = ci_.left[i];
    const double w = ci_.weight[i];
    const double* hx = half_x_.data() + i * H;
    const double* hy = half_y_.data() + i * H;
    for (int J = 0; J <= Nj; ++J) {
      rhs_[index(I0, J, 0)] += w * hx[J], rhs_[index(I0, J, 1)] += w * hy[J];
      if (I0 + 1 <= Ni) rhs_[index(I0 + 1, J, 0)] += (1.0 - w) * hx[J], rhs_[index(I0 + 1, J, 1)] += (1.0 - w) * hy[J];
    }
  }
  for (int I : {0, Ni})
    for (int J = 0; J <= Nj; ++J) rhs_[index(I, J, 0)] = 0.0;
  lu_.solve(rhs_.data());
  double worst = 0.0;
  for (int I = 0; I <= Ni; ++I)
    for (int J = 1; J <= Nj; ++J) {
      const double e = std::max(std::abs(rhs_[index(I, J, 0)]), std::abs(rhs_[index(I, J, 1)]));
      const double r = e / size_[I * (Nj + 1) + J];
      if (r > worst || std::isnan(r)) worst = r;
    }
  return worst;
}

void CoarseCorrection::add_to(StructuredGrid& g, std::vector<double>& p, std::vector<double>& q, double scale) {
  if (!ready_) return;
  const int Ni = ci_.cells(), Nj = cj_.cells();
  const std::size_t H = static_cast<std::size_t>(Nj) + 1;
  // Prolongation: across the columns, then along the rows of each column.
  for (int i = 0; i <= ni_; ++i) {
    const int I0 = ci_.left[i], I1 = std::min(I0 + 1, Ni);
    const double w = ci_.weight[i];
    double* hx = half_x_.data() + i * H;
    double* hy = half_y_.data() + i * H;
    for (int J = 0; J <= Nj; ++J) {
      hx[J] = scale * (w * rhs_[index(I0, J, 0)] + (1.0 - w) * rhs_[index(I1, J, 0)]);
      hy[J] = scale * (w * rhs_[index(I0, J, 1)] + (1.0 - w) * rhs_[index(I1, J, 1)]);
    }
  }
  for (int i = 0; i <= ni_; ++i) {
    const double* hx = half_x_.data() + i * H;
    const double* hy = half_y_.data() + i * H;
    double* x = &g.x[g.at(i, 0)];
    double* y = &g.y[g.at(i, 0)];
    const bool axis = i == 0 || i == ni_;
    if (!axis) p[i] += hx[0];
    q[i] += hy[0];
    for (int K = 0; K < Nj; ++K) {  // rows fine[K] + 1 .. fine[K + 1] from lines K (0: none) and K + 1
      const double lx = K >= 1 ? hx[K] : 0.0, ly = K >= 1 ? hy[K] : 0.0, ux = hx[K + 1], uy = hy[K + 1];
      const int lo = cj_.fine[K], hi = cj_.fine[K + 1];
      const double* w = cj_.weight.data();
      if (!axis)
        for (int j = lo + 1; j < hi; ++j) x[j] += w[j] * lx + (1.0 - w[j]) * ux;
      for (int j = lo + 1; j < hi; ++j) y[j] += w[j] * ly + (1.0 - w[j]) * uy;
      if (!axis) x[hi] += ux;  // on line K + 1
      y[hi] += uy;
    }
  }
}

}  // namespace cosim::grid
