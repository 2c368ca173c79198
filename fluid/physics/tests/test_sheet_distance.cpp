// The distance to a polyline sheet against exact distances: a segment seen
// beside and beyond its ends, and a regular polygon seen from its centre and
// from outside at its nodes.
#include "cosim/physics/sheet_distance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace cosim::physics {
namespace {

TEST(SheetDistance, OneSegmentBesideAndBeyondItsEnds) {
  const SheetDistance d({0.0, 2.0}, {1.0, 1.0});
  EXPECT_DOUBLE_EQ(d(1.0, 1.5), 0.5);    // above
  EXPECT_DOUBLE_EQ(d(1.0, 0.25), 0.75);  // below: both sides of the sheet
  EXPECT_DOUBLE_EQ(d(3.0, 1.0), 1.0);    // beyond the end
  EXPECT_DOUBLE_EQ(d(-3.0, 5.0), 5.0);   // beyond the start: the 3-4-5 triangle
  EXPECT_DOUBLE_EQ(d(0.5, 1.0), 0.0);    // on it
}

TEST(SheetDistance, RegularPolygonFromItsCentreAndOutside) {
  const int n = 37;  // nodes; the polygon closes on itself
  const double radius = 2.0;
  std::vector<double> r, y;
  for (int k = 0; k <= n; ++k) {
    const double a = 2 * M_PI * k / n;
    r.push_back(5.0 + radius * std::cos(a)), y.push_back(radius * std::sin(a));
  }
  const SheetDistance d(r, y);
  EXPECT_EQ(d.segments(), static_cast<std::size_t>(n));
  // From the centre every chord is at radius cos(pi / n).
  EXPECT_NEAR(d(5.0, 0.0), radius * std::cos(M_PI / n), 1e-14);
  // From outside, along a node's direction at twice the radius: the node, at one radius.
  std::vector<double> pr, py, out(n);
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    pr.push_back(5.0 + 2 * radius * std::cos(a)), py.push_back(2 * radius * std::sin(a));
  }
  d.distances(pr.data(), py.data(), n, out.data());
  for (int k = 0; k < n; ++k) EXPECT_NEAR(out[k], radius, 1e-13) << "node " << k;
}

TEST(SheetDistance, RepeatedNodesAreHarmless) {
  const SheetDistance d({0.0, 0.0, 1.0}, {0.0, 0.0, 0.0});  // a zero-length first segment
  EXPECT_DOUBLE_EQ(d(-1.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(d(0.5, -2.0), 2.0);
}

// The blocks that are skipped never hold a nearer point: the result equals the
// minimum over every segment, on a wavy polyline of many segments and points
// near and far from it.
TEST(SheetDistance, EqualsTheMinimumOverEverySegment) {
  std::vector<double> r, y;
  for (int k = 0; k <= 97; ++k) {
    const double s = k / 97.0;
    r.push_back(2.0 * std::sin(M_PI * s) + 0.1 * std::sin(17 * s)),
        y.push_back(std::cos(M_PI * s) + 0.05 * std::cos(23 * s));
  }
  const SheetDistance d(r, y);
  std::vector<double> pr, py;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 50; ++j) pr.push_back(0.05 * i + 0.001 * j * j), py.push_back(-1.5 + 0.06 * j + 0.002 * i);
  std::vector<double> got(pr.size());
  d.distances(pr.data(), py.data(), pr.size(), got.data());
  for (std::size_t p = 0; p < pr.size(); ++p) {
    double best = 1e300;
    for (std::size_t k = 0; k + 1 < r.size(); ++k) {
      const SheetDistance one({r[k], r[k + 1]}, {y[k], y[k + 1]});
      best = std::min(best, one(pr[p], py[p]));
    }
    ASSERT_EQ(got[p], best) << "point " << p;
  }
}

TEST(SheetDistance, TooFewNodesAreRefused) {
  EXPECT_THROW(SheetDistance({1.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(SheetDistance({1.0, 2.0}, {1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace cosim::physics
