// Acceleration methods on fixed-point problems with known answers.
#include "cosim/coupler/acceleration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

using cosim::AccelerationSettings;
using cosim::AccelerationType;

namespace {

// H(x) = A x + b with a contraction-free A (spectral radius > 1 for some
// problems): its fixed point x* = (I - A)^-1 b.
struct Linear {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  Eigen::VectorXd operator()(const Eigen::VectorXd& x) const { return A * x + b; }
  Eigen::VectorXd fixed_point() const { return (Eigen::MatrixXd::Identity(A.rows(), A.cols()) - A).lu().solve(b); }
};

int iterations_to_converge(AccelerationType type, const Linear& h, double omega, int max = 200) {
  AccelerationSettings s;
  s.type = type;
  s.relaxation = omega;
  auto acc = cosim::make_acceleration(s);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(h.b.size()), exact = h.fixed_point();
  for (int k = 1; k <= max; ++k) {
    Eigen::VectorXd xt = h(x);
    if ((xt - x).norm() <= 1e-10 * exact.norm()) {
      EXPECT_LT((xt - exact).norm(), 1e-8 * exact.norm()) << cosim::to_string(type);
      return k;
    }
    x = acc->next(x, xt);
  }
  return max + 1;
}

Linear added_mass_like(int n, double ratio) {
  // The loads map of a strongly added-mass-dominated problem: H(x) = -ratio x + b
  // plus a weak coupling between nodes; plain iteration diverges.
  Linear h{Eigen::MatrixXd::Zero(n, n), Eigen::VectorXd::LinSpaced(n, 1.0, 2.0)};
  for (int i = 0; i < n; ++i) {
    h.A(i, i) = -ratio * (1.0 + 0.1 * i / n);
    if (i + 1 < n) h.A(i, i + 1) = h.A(i + 1, i) = 0.05 * ratio;
  }
  return h;
}

}  // namespace

TEST(Acceleration, ConstantRelaxationConvergesWhenOmegaIsSmallEnough) {
  Linear h{Eigen::MatrixXd::Constant(1, 1, -10.0), Eigen::VectorXd::Constant(1, 3.0)};
  // x_{k+1} = x + omega (H x - x): contraction when |1 - 11 omega| < 1.
  EXPECT_LT(iterations_to_converge(AccelerationType::Constant, h, 0.09), 200);
  EXPECT_GT(iterations_to_converge(AccelerationType::Constant, h, 0.5), 200);
}

TEST(Acceleration, ConstantRelaxationOfOneHandsOnTheAnswerExactly) {
  AccelerationSettings s;
  s.type = AccelerationType::Constant;
  s.relaxation = 1.0;
  auto acc = cosim::make_acceleration(s);
  Eigen::VectorXd x(3), x_tilde(3);
  x << 12345.678, -0.1, 3e4;
  x_tilde << 12345.679, 0.3, 29999.99999;  // x + (x~ - x) would round
  Eigen::VectorXd next = acc->next(x, x_tilde);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(next(i), x_tilde(i)) << i;
}

TEST(Acceleration, AitkenIsExactOnAScalarLinearProblem) {
  Linear h{Eigen::MatrixXd::Constant(1, 1, -100.0), Eigen::VectorXd::Constant(1, 3.0)};
  // The second Aitken factor is the secant: x_2 is the fixed point.
  EXPECT_EQ(iterations_to_converge(AccelerationType::Aitken, h, 0.5), 3);
}

TEST(Acceleration, IqnIlsSolvesAnNDimensionalLinearProblemInAtMostNPlus2Iterations) {
  for (int n : {1, 3, 8}) {
    Linear h = added_mass_like(n, 100.0);
    EXPECT_LE(iterations_to_converge(AccelerationType::IqnIls, h, 0.01), n + 2) << "n = " << n;
  }
}

// The added-mass operator of a light shell couples the nodes and its
// eigenvalues span decades (the lowest mode carries the most fluid): here
// eigenvalues -100, -100/2, -100/4, ... in a random orthogonal basis.
Linear spread_spectrum(int n, double largest) {
  std::srand(7);
  Eigen::MatrixXd q = Eigen::MatrixXd::Random(n, n).householderQr().householderQ();
  Eigen::VectorXd eigenvalues(n);
  for (int i = 0; i < n; ++i) eigenvalues(i) = -largest / std::pow(2.0, i);
  return Linear{q * eigenvalues.asDiagonal() * q.transpose(), Eigen::VectorXd::LinSpaced(n, 1.0, 2.0)};
}

TEST(Acceleration, IqnIlsBeatsAitkenOnACoupledAddedMassProblem) {
  Linear h = spread_spectrum(25, 100.0);
  int aitken = iterations_to_converge(AccelerationType::Aitken, h, 0.01, 500);
  int iqn = iterations_to_converge(AccelerationType::IqnIls, h, 0.01, 500);
  std::cout << "iterations to 1e-10: Aitken " << aitken << ", IQN-ILS " << iqn << "\n";
  EXPECT_LT(iqn, aitken);
}

TEST(Acceleration, IqnIlsReusesColumnsOfEarlierSteps) {
  Linear h = added_mass_like(4, 50.0);
  AccelerationSettings s;
  s.relaxation = 0.01;
  s.reuse_steps = 4;
  auto acc = cosim::make_acceleration(s);
  std::vector<int> counts;
  for (int step = 0; step < 3; ++step) {
    h.b *= 1.1;  // a new right-hand side each step, same Jacobian
    Eigen::VectorXd x = Eigen::VectorXd::Zero(4);
    int k = 1;
    for (; k < 50; ++k) {
      Eigen::VectorXd xt = h(x);
      if ((xt - x).norm() <= 1e-10 * h.fixed_point().norm()) break;
      x = acc->next(x, xt);
    }
    acc->end_step();
    counts.push_back(k);
  }
  EXPECT_LT(counts[2], counts[0]);
  EXPECT_LE(counts[2], 2);  // the kept columns span the Jacobian: one update is exact
}

// Columns kept from a step whose Jacobian differs (a weakly coupled step,
// then a strongly added-mass-dominated one) make the first secant update
// overshoot by orders of magnitude; the safeguard drops them, restarts by
// relaxation from the best iterate, and the step converges to its own fixed
// point.
TEST(Acceleration, IqnIlsRestartsWhenReusedColumnsMislead) {
  AccelerationSettings s;
  s.relaxation = 0.001;
  s.reuse_steps = 4;
  auto acc = cosim::make_acceleration(s);
  auto solve_step = [&](const Linear& h) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(h.b.size());
    for (int k = 1; k < 100; ++k) {
      Eigen::VectorXd xt = h(x);
      if ((xt - x).norm() <= 1e-10 * h.fixed_point().norm()) {
        acc->end_step();
        return (xt - h.fixed_point()).norm() / h.fixed_point().norm();
      }
      x = acc->next(x, xt);
    }
    acc->end_step();
    return 1.0;
  };
  EXPECT_LT(solve_step(added_mass_like(4, 0.5)), 1e-8);
  EXPECT_EQ(acc->restarts(), 0);
  EXPECT_LT(solve_step(added_mass_like(4, 1000.0)), 1e-8);
  EXPECT_GE(acc->restarts(), 1);
}
