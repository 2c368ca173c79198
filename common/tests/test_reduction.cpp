// dot_product against exact sums: integer terms (every partial sum exact in
// double, so the result must be exact whatever the order) for every tail
// length, and the rounding bound of a lane sum on values of mixed sign.
#include "cosim/common/reduction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using cosim::dot_product;

TEST(DotProduct, ExactForIntegerTermsAtEveryLength) {
  for (std::size_t n = 0; n <= 40; ++n) {
    std::vector<double> a(n), b(n);
    long long exact = 0;
    for (std::size_t k = 0; k < n; ++k) {
      a[k] = static_cast<double>(static_cast<long long>(k * 7 % 13) - 6);
      b[k] = static_cast<double>(static_cast<long long>(k * 5 % 11) - 3);
      exact += static_cast<long long>(a[k]) * static_cast<long long>(b[k]);
    }
    EXPECT_EQ(dot_product(a.data(), b.data(), n), static_cast<double>(exact)) << "n = " << n;
  }
}

TEST(DotProduct, WithinTheRoundingBoundOfItsLanes) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::size_t n = 5881;  // the C-9 grid's cell count plus a tail
  std::vector<double> a(n), b(n);
  long double exact = 0, magnitude = 0;
  for (std::size_t k = 0; k < n; ++k) {
    a[k] = u(rng), b[k] = u(rng);
    exact += static_cast<long double>(a[k]) * b[k];
    magnitude += std::abs(static_cast<long double>(a[k]) * b[k]);
  }
  // |error| <= (n / lanes + log2(lanes) + 1) eps sum |a_k b_k| (Higham, Accuracy and Stability, 3.1).
  const double eps = 0.5 * std::numeric_limits<double>::epsilon();
  const double bound = (n / cosim::kDotLanes + 4) * eps * static_cast<double>(magnitude);
  EXPECT_LE(std::abs(dot_product(a.data(), b.data(), n) - static_cast<double>(exact)), bound);
}
