// Lagrange mapping along arc length: exact for polynomials up to its degree,
// and only up to it.
#include "cosim/common/mapping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

std::vector<double> uneven(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(0.2, 1.0);
  std::vector<double> p(n, 0.0);
  for (int i = 1; i < n; ++i) p[i] = p[i - 1] + jitter(rng);
  for (double& v : p) v /= p.back();
  return p;
}

double poly(double x, int degree) {
  double v = 0.3;
  for (int k = 1; k <= degree; ++k) v += std::pow(-1.0, k) * (k + 0.5) * std::pow(x, k);
  return v;
}

}  // namespace

class MappingDegree : public ::testing::TestWithParam<int> {};

TEST_P(MappingDegree, ExactForPolynomialsUpToDegreeBothWays) {
  const int degree = GetParam();
  std::vector<double> coarse = uneven(25, 1), fine = uneven(71, 2);
  for (auto [from, to] : {std::pair{coarse, fine}, std::pair{fine, coarse}}) {
    cosim::LagrangeMap map(from, to, degree);
    for (int d = 0; d <= degree; ++d) {
      std::vector<double> f(from.size());
      for (std::size_t i = 0; i < from.size(); ++i) f[i] = poly(from[i], d);
      std::vector<double> g = map.apply(f);
      for (std::size_t k = 0; k < to.size(); ++k) EXPECT_NEAR(g[k], poly(to[k], d), 1e-12) << "degree " << d;
    }
    // One degree more is not reproduced: the test can fail.
    std::vector<double> f(from.size());
    for (std::size_t i = 0; i < from.size(); ++i) f[i] = poly(from[i], degree + 1);
    std::vector<double> g = map.apply(f);
    double worst = 0;
    for (std::size_t k = 0; k < to.size(); ++k) worst = std::max(worst, std::abs(g[k] - poly(to[k], degree + 1)));
    EXPECT_GT(worst, 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Degrees, MappingDegree, ::testing::Values(1, 2, 3, 5));

TEST(Mapping, ConvergesAtItsOrderOnSmoothData) {
  // Error of degree-p interpolation of sin falls like h^(p+1).
  const int degree = 3;
  double previous = 0;
  for (int n : {16, 32, 64}) {
    std::vector<double> src(n), dst(200);
    for (int i = 0; i < n; ++i) src[i] = double(i) / (n - 1);
    for (int k = 0; k < 200; ++k) dst[k] = (k + 0.5) / 200;
    std::vector<double> f(n);
    for (int i = 0; i < n; ++i) f[i] = std::sin(3 * src[i]);
    auto g = cosim::LagrangeMap(src, dst, degree).apply(f);
    double err = 0;
    for (int k = 0; k < 200; ++k) err = std::max(err, std::abs(g[k] - std::sin(3 * dst[k])));
    if (previous > 0) {
      EXPECT_GT(std::log2(previous / err), 3.6);
    }
    previous = err;
  }
}

TEST(Mapping, ResamplesAStraightLineExactly) {
  std::vector<double> r{0, 0.3, 1.0, 1.2}, y{0, -0.15, -0.5, -0.6}, r2, y2;
  cosim::resample_curve(r, y, {0.0, 0.25, 0.5, 1.0}, 1, r2, y2);
  EXPECT_NEAR(r2[1], 0.3, 1e-12);
  EXPECT_NEAR(y2[2], -0.3, 1e-12);
}

TEST(Mapping, RejectsBadInput) {
  EXPECT_THROW(cosim::LagrangeMap({0, 1}, {0.5}, 3), std::invalid_argument);
  EXPECT_THROW(cosim::LagrangeMap({0, 0.5, 0.5, 1}, {0.5}, 1), std::invalid_argument);
  cosim::LagrangeMap map({0, 0.5, 1}, {0.25}, 2);
  EXPECT_THROW(map.apply({1, 2}), std::invalid_argument);
}
