// Tridiagonal solves against Eigen's dense LU on random diagonally dominant
// systems: every form (top-down, twisted, a twisted pair, the ratio form and
// its kept factors), one and several right-hand sides, systems that start at
// an offset row, and the lengths where the twisted solve meets (odd and even,
// and below four rows, where it falls back to the top-down one).
#include "cosim/common/tridiagonal.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <random>
#include <vector>

namespace {

// Rows first..last of a system stored at indices 0..last, with K right-hand
// sides; |b_j| >= |a_j| + |c_j| + 0.5 (strictly dominant), signs mixed.
struct System {
  int first, last;
  std::vector<double> a, b, c;
  std::vector<std::vector<double>> r;
  System(int first_row, int last_row, int rhs, std::mt19937& rng) : first(first_row), last(last_row) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int n = last + 1;
    a.assign(n, 0.0), b.assign(n, 0.0), c.assign(n, 0.0), r.assign(rhs, std::vector<double>(n, 0.0));
    for (int j = first; j <= last; ++j) {
      a[j] = j > first ? u(rng) : 0.0;
      c[j] = j < last ? u(rng) : 0.0;
      const double dominant = std::abs(a[j]) + std::abs(c[j]) + 0.5 + 0.5 * std::abs(u(rng));
      b[j] = u(rng) < 0 ? -dominant : dominant;
      for (auto& v : r) v[j] = 10.0 * u(rng);
    }
  }
  int rows() const { return last - first + 1; }
  // The dense solution of right-hand side k (rows first..last).
  Eigen::VectorXd dense(int k) const {
    const int n = rows();
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd rhs(n);
    for (int i = 0; i < n; ++i) {
      const int j = first + i;
      m(i, i) = b[j];
      if (i > 0) m(i, i - 1) = a[j];
      if (i < n - 1) m(i, i + 1) = c[j];
      rhs(i) = r[k][j];
    }
    return m.fullPivLu().solve(rhs);
  }
};

// x (rows first..last) against the dense solution, to rounding.
void expect_solution(const System& s, int k, const double* x, const char* form) {
  const Eigen::VectorXd want = s.dense(k);
  const double scale = want.lpNorm<Eigen::Infinity>();
  for (int i = 0; i < s.rows(); ++i)
    EXPECT_NEAR(x[s.first + i], want(i), 1e-13 * scale)
        << form << ", rows " << s.first << ".." << s.last << ", rhs " << k << ", row " << s.first + i;
}

// The LU of s on a copy of its diagonal (b), solving in place of its right-hand sides.
template <int K>
cosim::TridiagonalLU<K> lu_of(System& s, std::vector<double>& b) {
  b = std::vector<double>(s.b);
  cosim::TridiagonalLU<K> lu{s.a.data(), b.data(), s.c.data(), {}};
  for (int k = 0; k < K; ++k) lu.r[k] = s.r[k].data();
  return lu;
}

template <int K>
void check_lu(int first, int last, std::mt19937& rng) {
  for (bool twisted : {false, true}) {
    System s(first, last, K, rng);
    const System original = s;
    std::vector<double> b;
    cosim::TridiagonalLU<K> lu = lu_of<K>(s, b);
    if (twisted) lu.solve_twisted(first, last);
    else
      lu.solve(first, last);
    for (int k = 0; k < K; ++k) expect_solution(original, k, s.r[k].data(), twisted ? "twisted" : "top-down");
  }
}

TEST(Tridiagonal, TopDownAndTwistedSolveDominantSystems) {
  std::mt19937 rng(2024);
  for (int first : {0, 1, 2})
    for (int rows = 1; rows <= 13; ++rows) {
      check_lu<1>(first, first + rows - 1, rng);
      check_lu<2>(first, first + rows - 1, rng);
      check_lu<6>(first, first + rows - 1, rng);
    }
  check_lu<6>(2, 120, rng);
  check_lu<1>(0, 501, rng);
}

TEST(Tridiagonal, TwistedPairSolvesBothSystems) {
  std::mt19937 rng(7);
  for (int s_rows : {2, 3, 4, 5, 9, 40})
    for (int t_rows : {2, 4, 7, 10, 41}) {
      System s(1, s_rows, 1, rng), t(0, t_rows - 1, 1, rng);
      const System s0 = s, t0 = t;
      std::vector<double> sb, tb;
      cosim::TridiagonalLU<1> ls = lu_of<1>(s, sb), lt = lu_of<1>(t, tb);
      cosim::solve_twisted_pair(ls, s.first, s.last, lt, t.first, t.last);
      expect_solution(s0, 0, s.r[0].data(), "pair (s)");
      expect_solution(t0, 0, t.r[0].data(), "pair (t)");
    }
}

// The twisted pair gives the bits of each system solved twisted alone.
TEST(Tridiagonal, TwistedPairIsTwoTwistedSolves) {
  std::mt19937 rng(11);
  System s(1, 30, 1, rng), t(0, 17, 1, rng);
  System s_alone = s, t_alone = t;
  std::vector<double> sb, tb, sab, tab;
  cosim::TridiagonalLU<1> ls = lu_of<1>(s, sb), lt = lu_of<1>(t, tb);
  cosim::solve_twisted_pair(ls, s.first, s.last, lt, t.first, t.last);
  lu_of<1>(s_alone, sab).solve_twisted(s.first, s.last);
  lu_of<1>(t_alone, tab).solve_twisted(t.first, t.last);
  EXPECT_EQ(s.r[0], s_alone.r[0]);
  EXPECT_EQ(t.r[0], t_alone.r[0]);
}

// The ratio form row by row, and with the factors kept for several
// right-hand sides (both from row 0).
TEST(Tridiagonal, RatioFormAndItsFactorsSolveDominantSystems) {
  std::mt19937 rng(99);
  for (int n = 1; n <= 40; n += 3) {
    const System s(0, n - 1, 3, rng);
    std::vector<double> l(n), u(n), g(n), y(n);  // the couplings of the M-matrix sign convention
    for (int j = 0; j < n; ++j) l[j] = -s.a[j], u[j] = -s.c[j];
    for (int k = 0; k < 3; ++k) {
      for (int j = 0; j < n; ++j)
        cosim::ratio_row(l[j], s.b[j], u[j], s.r[k][j], j > 0 ? g[j - 1] : 0.0, j > 0 ? y[j - 1] : 0.0, g[j], y[j]);
      for (int j = n - 2; j >= 0; --j) y[j] = cosim::ratio_back(y[j], g[j], y[j + 1]);
      expect_solution(s, k, y.data(), "ratio form");
    }
    std::vector<double> inv(n), low(n), ratio(n), x(n);
    cosim::factor_ratio(n, l.data(), s.b.data(), u.data(), inv.data(), low.data(), ratio.data());
    EXPECT_EQ(ratio, g);  // the same pivots and ratios as row by row
    for (int k = 0; k < 3; ++k) {
      double before = 0.0;
      for (int j = 0; j < n; ++j) x[j] = before = cosim::factored_forward(s.r[k][j], inv[j], low[j], before);
      for (int j = n - 2; j >= 0; --j) x[j] = cosim::ratio_back(x[j], ratio[j], x[j + 1]);
      expect_solution(s, k, x.data(), "kept factors");
    }
  }
}

}  // namespace
