// Smooth random deformations of a canopy shape and a scripted inflation
// sequence keep every Jacobian positive and the cells as square as docs/grid.md
// reports (min scaled Jacobian 0.40 and 0.47, at most 105 and 38 sweeps); the
// update from the previous grid matches a from-scratch solve to 1.5e-5 and
// 1.2e-5 of the local cell size.
#include "cosim/grid/c_grid.hpp"
#include "cosim/grid/quality.hpp"

#include "canopy_shapes.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <random>

using namespace cosim;
using namespace cosim::grid;
using shapes::cap_cone;
using shapes::kC9Meridian;

namespace {

// Normal displacement sum_k a_k sin(k pi s / L) (k = 1..4), zero at the apex.
Meridian deform(const Meridian& m, std::mt19937& rng, double amplitude) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double a[5];
  for (double& v : a) v = u(rng) * amplitude;
  const std::vector<double> s = arc_length(m.r, m.y);
  Meridian out = m;
  for (std::size_t n = 1; n < m.size(); ++n) {
    const std::size_t p = n - 1, q = std::min(n + 1, m.size() - 1);
    const double tr = m.r[q] - m.r[p], ty = m.y[q] - m.y[p], len = std::hypot(tr, ty);
    double d = 0.0;
    for (int k = 1; k <= 4; ++k) d += a[k] * std::sin(k * M_PI * s[n] / s.back()) / k;
    out.r[n] += d * (-ty / len);
    out.y[n] += d * (tr / len);
  }
  return out;
}

// Largest vertex distance between two grids, relative to the shortest edge at the vertex.
double relative_difference(const StructuredGrid& a, const StructuredGrid& b) {
  double worst = 0.0;
  for (int i = 0; i <= a.ni; ++i)
    for (int j = 1; j < a.nj; ++j) {
      double h = INFINITY;
      const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int ii = i + di[k], jj = j + dj[k];
        if (ii < 0 || ii > a.ni) continue;
        h = std::min(h, std::hypot(a.X(ii, jj) - a.X(i, j), a.Y(ii, jj) - a.Y(i, j)));
      }
      worst = std::max(worst, std::hypot(a.X(i, j) - b.X(i, j), a.Y(i, j) - b.Y(i, j)) / h);
    }
  return worst;
}

}  // namespace

TEST(CanopyGrid, SmoothRandomDeformationsKeepEveryJacobianPositive) {
  GridSettings s;
  CGrid grid(s);
  const Meridian base = cap_cone(kC9Meridian, 1.2, 1.3, 25);
  ASSERT_TRUE(grid.generate(base, 0.0).converged);
  std::mt19937 rng(20240611);
  double min_sj = INFINITY;
  int worst_sweeps = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const SolveReport r = grid.update(deform(base, rng, 0.15), 0.0);
    const QualityReport q = assess_quality(grid.grid(), grid.layout(), s.first_cell_m);
    EXPECT_TRUE(r.converged) << "trial " << trial;
    EXPECT_EQ(q.folded_cells, 0) << "trial " << trial << ": " << format_quality(q);
    EXPECT_GT(q.min_jacobian, 0.0);
    min_sj = std::min(min_sj, q.min_scaled_jacobian);
    worst_sweeps = std::max(worst_sweeps, r.iterations);
  }
  std::cout << "[random deformations] min scaled Jacobian " << min_sj << ", most sweeps " << worst_sweeps << "\n";
  EXPECT_GT(min_sj, 0.39);       // 0.3956 (docs/grid.md: 0.40)
  EXPECT_LE(worst_sweeps, 110);  // 105
}

// Initial conical shape (cone 25 degrees from the axis under a 0.4 m cap) -> apex-first inflation -> full opening ->
// breathing
// -> apex indentation, with the system falling; updated frame to frame.
TEST(CanopyGrid, ScriptedInflationSequenceStaysValid) {
  GridSettings s;
  CGrid grid(s);
  struct Frame {
    double cap_length, cap_angle, dip;
  };
  std::vector<Frame> frames;
  for (int n = 0; n <= 8; ++n) {  // the cap grows from the apex
    const double f = n / 8.0;
    frames.push_back({0.4 + f * (kC9Meridian - 0.4), 1.13 + f * (1.45 - 1.13), 0.0});
  }
  for (int n = 1; n <= 4; ++n) frames.push_back({kC9Meridian, 1.45 + 0.12 * std::sin(n * M_PI / 2), 0.0});
  for (int n = 1; n <= 4; ++n) frames.push_back({kC9Meridian, 1.45, 0.04 * n});  // apex pushed in
  double min_jac = INFINITY, min_sj = INFINITY, worst_wall = 0.0;
  int most_sweeps = 0;
  for (std::size_t n = 0; n < frames.size(); ++n) {
    const double payload = -0.05 * n;  // the far field translates with the payload
    const Meridian m =
        cap_cone(kC9Meridian, frames[n].cap_length, frames[n].cap_angle, 25, payload + 3.0, frames[n].dip);
    const SolveReport r = n == 0 ? grid.generate(m, payload) : grid.update(m, payload);
    const QualityReport q = assess_quality(grid.grid(), grid.layout(), s.first_cell_m);
    EXPECT_TRUE(r.converged) << "frame " << n;
    EXPECT_EQ(q.folded_cells, 0) << "frame " << n << ": " << format_quality(q);
    min_jac = std::min(min_jac, q.min_jacobian);
    min_sj = std::min(min_sj, q.min_scaled_jacobian);
    worst_wall = std::max(worst_wall, q.worst_wall_angle_deg);
    if (n > 0) most_sweeps = std::max(most_sweeps, r.iterations);
  }
  EXPECT_GT(min_jac, 0.0);
  std::cout << "[inflation sequence] min Jacobian " << min_jac << " m2, min scaled Jacobian " << min_sj
            << ", worst wall angle " << worst_wall << " deg, most sweeps per update " << most_sweeps << "\n";
  EXPECT_GT(min_sj, 0.46);      // 0.4663 (docs/grid.md: 0.47)
  EXPECT_LT(worst_wall, 1e-9);  // 1.1e-12 deg: the first eta line leaves the wall at 90 degrees
  EXPECT_LE(most_sweeps, 40);   // 38
}

TEST(CanopyGrid, UpdateMatchesAFromScratchSolve) {
  GridSettings s;
  CGrid stepped(s);
  const Meridian a = cap_cone(kC9Meridian, 1.2, 1.3, 25);
  const Meridian b = cap_cone(kC9Meridian, 1.3, 1.35, 25, -0.02);
  ASSERT_TRUE(stepped.generate(a, 0.0).converged);
  const SolveReport r = stepped.update(b, -0.02);
  ASSERT_TRUE(r.converged);
  CGrid scratch(s);
  ASSERT_TRUE(scratch.generate(b, -0.02, stepped.far_field().centre_y).converged);
  const double diff = relative_difference(stepped.grid(), scratch.grid());
  std::cout << "[update vs scratch] max vertex difference " << diff << " of the local cell size (tolerance "
            << s.tolerance << "), update sweeps " << r.iterations << "\n";
  // Both stop at a residual of `tolerance` (point-Jacobi correction per local
  // cell size); with a contraction rate near 0.97 per sweep the error is up to
  // ~1/(1 - 0.97) = 33 times that; measured 15.5 times (1.55e-5).
  EXPECT_LT(diff, 20.0 * s.tolerance);
  EXPECT_LE(r.iterations, 30);  // 26
}

TEST(CanopyGrid, UpdateIsDeterministic) {
  GridSettings s;
  CGrid one(s), two(s);
  const Meridian a = cap_cone(kC9Meridian, 1.0, 1.3, 25), b = cap_cone(kC9Meridian, 1.1, 1.3, 25);
  one.generate(a, 0.0);
  two.generate(a, 0.0);
  one.update(b, 0.0);
  two.update(b, 0.0);
  EXPECT_EQ(one.grid().x, two.grid().x);
  EXPECT_EQ(one.grid().y, two.grid().y);
}

// The extrapolated start (displacements of the last steps plus the blend of
// the boundary's departure from them) is used from the second update of a
// smooth motion on; after a run of such steps the grid should still be the
// solution for the last shape to the solver tolerance. The slowest mode, the
// sliding of the outer rows and the axis vertices (which a local residual of
// 1e-6 alone leaves at 3.7e-4 of the local cell size, at i = ni, j ~ 30), is
// what the coarse-grid part of the stopping test measures.
TEST(CanopyGrid, ExtrapolatedUpdatesMatchAFromScratchSolve) {
  GridSettings s;
  CGrid stepped(s);
  auto shape = [](double f) { return cap_cone(kC9Meridian, 1.2 + 0.02 * f, 1.3 + 0.01 * f, 25, -0.002 * f); };
  ASSERT_TRUE(stepped.generate(shape(0.0), 0.0).converged);
  int sweeps = 0;
  for (int n = 1; n <= 12; ++n) {
    const SolveReport r = stepped.update(shape(n / 12.0), -0.002 * n / 12.0);
    ASSERT_TRUE(r.converged) << "step " << n;
    if (n > 2) sweeps = std::max(sweeps, r.iterations);
  }
  CGrid scratch(s);
  ASSERT_TRUE(scratch.generate(shape(1.0), -0.002, stepped.far_field().centre_y).converged);
  const double diff = relative_difference(stepped.grid(), scratch.grid());
  std::cout << "[extrapolated updates vs scratch] max vertex difference " << diff
            << " of the local cell size, most sweeps per update after the second " << sweeps << "\n";
  EXPECT_LT(diff, 15.0 * s.tolerance);  // 1.2e-5
  EXPECT_LE(sweeps, 6);                 // 4
}

// Absurd shapes are refused before any sweep, naming what is wrong, instead of
// being swept on NaN to the iteration limit.
TEST(CanopyGrid, AbsurdShapesAreRefusedAtOnce) {
  GridSettings s;
  const Meridian base = cap_cone(kC9Meridian, 1.2, 1.3, 25);
  auto refused = [&](const Meridian& m, const std::string& why) {
    CGrid grid(s);
    const auto start = std::chrono::steady_clock::now();
    try {
      grid.generate(m, 0.0);
      ADD_FAILURE() << "accepted: " << why;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.5);
  };
  Meridian collapsed = base;
  for (std::size_t k = 0; k < collapsed.size(); ++k) collapsed.r[k] = 0.0, collapsed.y[k] = 1.0;
  refused(collapsed, "collapsed");
  Meridian off_axis = base;
  for (double& r : off_axis.r) r += 0.5;
  refused(off_axis, "off the symmetry axis");
  Meridian huge = base;
  for (std::size_t k = 0; k < huge.size(); ++k) huge.r[k] *= 1e150, huge.y[k] *= 1e150;
  refused(huge, "beyond the far field");
  Meridian nan = base;
  nan.y[7] = NAN;
  refused(nan, "body node 7 is not finite");
}
