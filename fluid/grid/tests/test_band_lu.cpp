// The coarse-grid correction's banded LU (LAPACK dgbtrf/dgbtrs) against a
// dense solve, and its errors on NaN input: its own checks, LAPACKE's scans
// being skipped (the _work calls).
#include "cosim/grid/coarse_correction.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <stdexcept>

namespace {

using cosim::grid::BandLU;

constexpr int kN = 40, kLower = 4, kUpper = 3;

// A random band matrix (not diagonally dominant: the pivoting is used), in
// the LU's storage and densely.
Eigen::MatrixXd fill(BandLU& lu, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  lu.resize(kN, kLower, kUpper);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(kN, kN);
  for (int c = 0; c < kN; ++c)
    for (int r = std::max(0, c - kUpper); r <= std::min(kN - 1, c + kLower); ++r) dense(r, c) = lu.at(r, c) = u(rng);
  return dense;
}

TEST(BandLU, SolvesLikeADenseLU) {
  std::mt19937 rng(5);
  BandLU lu;
  const Eigen::MatrixXd a = fill(lu, rng);
  ASSERT_TRUE(lu.factor());
  for (int rhs = 0; rhs < 3; ++rhs) {
    Eigen::VectorXd b = Eigen::VectorXd::Random(kN), x = b;
    lu.solve(x.data());
    const Eigen::VectorXd want = a.fullPivLu().solve(b);
    EXPECT_LT((x - want).lpNorm<Eigen::Infinity>(), 1e-10 * want.lpNorm<Eigen::Infinity>());
    EXPECT_LT((a * x - b).lpNorm<Eigen::Infinity>(), 1e-12);
  }
}

TEST(BandLU, ReportsASingularMatrix) {
  std::mt19937 rng(6);
  BandLU lu;
  fill(lu, rng);
  for (int c = std::max(0, 7 - kLower); c <= std::min(kN - 1, 7 + kUpper); ++c) lu.at(7, c) = 0.0;  // a zero row
  EXPECT_FALSE(lu.factor());
}

TEST(BandLU, RefusesNaNInTheMatrixOrTheRightHandSide) {
  std::mt19937 rng(7);
  BandLU lu;
  fill(lu, rng);
  lu.at(12, 10) = NAN;
  EXPECT_THROW(lu.factor(), std::logic_error);
  fill(lu, rng);
  ASSERT_TRUE(lu.factor());
  Eigen::VectorXd b = Eigen::VectorXd::Random(kN);
  b(31) = NAN;
  try {
    lu.solve(b.data());
    ADD_FAILURE() << "a NaN right-hand side was solved";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("row 31"), std::string::npos) << e.what();
  }
}

// An infinite entry leaves NaN in the factors (inf - inf): refused when
// factored rather than solved with.
TEST(BandLU, RefusesFactorsWithNaN) {
  std::mt19937 rng(8);
  BandLU lu;
  fill(lu, rng);
  lu.at(20, 20) = lu.at(21, 20) = INFINITY;
  EXPECT_THROW(lu.factor(), std::logic_error);
}

}  // namespace
