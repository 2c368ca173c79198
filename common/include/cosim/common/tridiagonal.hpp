// Tridiagonal systems
//   a_j x_(j-1) + b_j x_j + c_j x_(j+1) = r_j,   j = first .. last
// (a_first and c_last not read) by Gaussian elimination without pivoting, the
// Thomas algorithm: stable for diagonally dominant rows (Golub & Van Loan,
// Matrix Computations, 4th ed., 2013, sec. 4.3). The line solves of the
// grid, the momentum predictor and the pressure multigrid all go through here.
//
// Two forms of the same elimination; a caller's bits depend on the exact order
// of the floating-point operations, so each caller keeps its form:
//
// * TridiagonalLU<K>, in place, K right-hand sides sharing the matrix: row j
//   is reduced by the multiplier m_j = a_j / beta_(j-1), beta_j = b_j - m_j
//   c_(j-1), with the pivots kept as reciprocals (one division a row whatever
//   K). Solved from the top down, or from both ends toward the middle (a
//   twisted factorisation, van der Vorst, Parallel Comput. 5, 45, 1987: two
//   independent dependency chains of half the length), or row by row by a
//   caller that steps several systems together.
// * The ratio form, row by row for callers that assemble each row as they go,
//   written for the fluid's M-matrix rows d_j x_j - l_j x_(j-1) - u_j x_(j+1)
//   = s_j (d = b, s = r, and l = -a, u = -c the couplings to the neighbours:
//   no negations in the loops): beta_j = d_j - l_j g_(j-1), g_j = u_j /
//   beta_j, y_j = (s_j + l_j y_(j-1)) / beta_j from the top (g, y = 0 before
//   the first row), then x_j = y_j + g_j x_(j+1) from the bottom.
//   factor_ratio keeps 1 / beta_j, l_j / beta_j and g_j of a matrix used for
//   many right-hand sides: a multiply-add a row each way.
//
// Header-only: these are the inner loops of the line solvers, to be inlined.
#pragma once

#include <array>

namespace cosim {

template <int K>
struct TridiagonalLU {
  const double* a;  // sub-diagonal: a[j] multiplies x_(j-1) in row j
  double* b;        // main diagonal; the reciprocals of the pivots once eliminated
  const double* c;  // super-diagonal: c[j] multiplies x_(j+1) in row j
  double* r[K];     // right-hand sides; the solutions once substituted

  // The end row of an elimination chain: its pivot is its diagonal.
  void start(int j) { b[j] = 1.0 / b[j]; }
  // Row j reduced by row j - 1 (elimination from the top).
  void down(int j) {
    const double m = a[j] * b[j - 1];
    b[j] = 1.0 / (b[j] - m * c[j - 1]);
    for (int k = 0; k < K; ++k) r[k][j] -= m * r[k][j - 1];
  }
  // Row j reduced by row j + 1 (elimination from the bottom).
  void up(int j) {
    const double m = c[j] * b[j + 1];
    b[j] = 1.0 / (b[j] - m * a[j + 1]);
    for (int k = 0; k < K; ++k) r[k][j] -= m * r[k][j + 1];
  }
  // The last row of a top-down elimination: x = r / beta.
  void finish(int j) {
    for (int k = 0; k < K; ++k) r[k][j] *= b[j];
  }
  // x_j of a row reduced from the top, from x_(j+1).
  void from_below(int j) {
    for (int k = 0; k < K; ++k) r[k][j] = (r[k][j] - c[j] * r[k][j + 1]) * b[j];
  }
  // x_j of a row reduced from the bottom, from x_(j-1).
  void from_above(int j) {
    for (int k = 0; k < K; ++k) r[k][j] = (r[k][j] - a[j] * r[k][j - 1]) * b[j];
  }
  // Rows mid (reduced from the top) and mid + 1 (from the bottom) of a
  // twisted elimination close the system: x_m = (r_m - c_m x_(m+1)) / beta_m
  // and a_(m+1) x_m + beta_(m+1) x_(m+1) = r_(m+1). One right-hand side takes
  // one division by the reduced pivot; more share its reciprocal.
  void meet(int mid) {
    const double m = a[mid + 1] * b[mid];
    const double pivot = 1.0 / b[mid + 1] - m * c[mid];
    if constexpr (K == 1) {
      r[0][mid + 1] = (r[0][mid + 1] - m * r[0][mid]) / pivot;
      r[0][mid] = (r[0][mid] - c[mid] * r[0][mid + 1]) * b[mid];
    } else {
      const double inverse = 1.0 / pivot;
      for (int k = 0; k < K; ++k) {
        r[k][mid + 1] = (r[k][mid + 1] - m * r[k][mid]) * inverse;
        r[k][mid] = (r[k][mid] - c[mid] * r[k][mid + 1]) * b[mid];
      }
    }
  }

  // Rows first..last from the top down.
  void solve(int first, int last) {
    start(first);
    for (int j = first + 1; j <= last; ++j) down(j);
    finish(last);
    for (int j = last - 1; j >= first; --j) from_below(j);
  }

  // Rows first..last from both ends at once: first..mid from the top,
  // mid + 1..last from the bottom (top-down below four rows).
  void solve_twisted(int first, int last) {
    if (last - first < 3) {
      solve(first, last);
      return;
    }
    const int mid = (first + last) / 2;
    start(first), start(last);
    int top = first + 1, bottom = last - 1;
    for (; top <= mid && bottom > mid; ++top, --bottom) down(top), up(bottom);
    for (; top <= mid; ++top) down(top);
    for (; bottom > mid; --bottom) up(bottom);
    meet(mid);
    int above = mid - 1, below = mid + 2;
    for (; above >= first && below <= last; --above, ++below) from_below(above), from_above(below);
    for (; above >= first; --above) from_below(above);
    for (; below <= last; ++below) from_above(below);
  }
};

// Two independent systems, s on rows s_first..s_last and t on t_first..t_last
// (each at least two rows), solved twisted together: four dependency chains
// in flight instead of two, the elimination being bound by the latency of its
// divisions.
template <int K>
void solve_twisted_pair(TridiagonalLU<K>& s, int s_first, int s_last, TridiagonalLU<K>& t, int t_first, int t_last) {
  const int s_mid = (s_first + s_last) / 2, t_mid = (t_first + t_last) / 2;
  s.start(s_first), s.start(s_last), t.start(t_first), t.start(t_last);
  int st = s_first + 1, sb = s_last - 1, tt = t_first + 1, tb = t_last - 1;
  while (st <= s_mid || sb > s_mid || tt <= t_mid || tb > t_mid) {
    if (st <= s_mid) s.down(st++);
    if (sb > s_mid) s.up(sb--);
    if (tt <= t_mid) t.down(tt++);
    if (tb > t_mid) t.up(tb--);
  }
  s.meet(s_mid), t.meet(t_mid);
  int sa = s_mid - 1, sw = s_mid + 2, ta = t_mid - 1, tw = t_mid + 2;
  while (sa >= s_first || sw <= s_last || ta >= t_first || tw <= t_last) {
    if (sa >= s_first) s.from_below(sa--);
    if (sw <= s_last) s.from_above(sw++);
    if (ta >= t_first) t.from_below(ta--);
    if (tw <= t_last) t.from_above(tw++);
  }
}

// The ratio form's pivot of row j: beta_j = d_j - l_j g_(j-1).
inline double ratio_pivot(double l, double d, double g_before) { return d - l * g_before; }

// Row j of the ratio form's elimination: g_j = u_j / beta_j and
// y_j = (s_j + l_j y_(j-1)) / beta_j from row j - 1's g and y.
inline void ratio_row(double l, double d, double u, double s, double g_before, double y_before, double& g, double& y) {
  const double pivot = ratio_pivot(l, d, g_before);
  g = u / pivot;
  y = (s + l * y_before) / pivot;
}

// The back substitution x_j = y_j + g_j x_(j+1).
inline double ratio_back(double y, double g, double x_after) { return y + g * x_after; }

// One system's rows and the ratio form's factors of them (factor_ratio).
struct RatioFactors {
  const double *l, *d, *u;
  double *inv_pivot, *l_over_pivot, *g;
};

// The ratio form's factors of rows 0..n-1 of K independent systems, for many
// right-hand sides: per row 1 / beta_j, l_j / beta_j and g_j (l[0] multiplies
// a zero: the first row's pivot is d_0). The systems go row by row together:
// each one's arithmetic is what it is alone (identical results), and their chains
// of divisions overlap instead of waiting on each other.
template <int K>
inline void factor_ratio(int n, const std::array<RatioFactors, K>& systems) {
  std::array<double, K> g_before{};
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < K; ++k) {
      const RatioFactors& s = systems[k];
      const double pivot = ratio_pivot(s.l[j], s.d[j], g_before[k]);
      s.inv_pivot[j] = 1.0 / pivot;
      s.l_over_pivot[j] = s.l[j] * s.inv_pivot[j];
      s.g[j] = g_before[k] = s.u[j] / pivot;
    }
}

// One system.
inline void factor_ratio(int n, const double* l, const double* d, const double* u, double* inv_pivot,
                         double* l_over_pivot, double* g) {
  factor_ratio<1>(n, {RatioFactors{l, d, u, inv_pivot, l_over_pivot, g}});
}

// A right-hand side's row j with the factors of factor_ratio:
// y_j = s_j / beta_j + (l_j / beta_j) y_(j-1).
inline double factored_forward(double s, double inv_pivot, double l_over_pivot, double y_before) {
  return s * inv_pivot + l_over_pivot * y_before;
}

}  // namespace cosim
