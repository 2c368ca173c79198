// The kernels on several threads (cosim/common/threads.hpp, fluid.threads): the
// multigrid V-cycle and operator and the implicit predictor's sweeps give
// bit-identical results on 2 and 3 threads and on 1; the CG, whose dot products
// sum in blocks on more than one thread, agrees within its tolerance and is
// bit-identical between 2 and 3 threads.
#include "cosim/common/threads.hpp"
#include "cosim/flow/ale_solver.hpp"
#include "cosim/flow/implicit_momentum.hpp"
#include "cosim/flow/multigrid.hpp"
#include "cosim/flow/pressure_solver.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

namespace cosim::flow {
namespace {

// Odd and even counts (61 x 46 -> 31 x 23 -> 16 x 12: single end lines,
// pairs and the clamped parents at both ends), thin cells at y = 0.
FvMesh stretched_mesh() { return testing::stretched_wall_mesh(61, 46); }

// A baffle's links and a few between cells of one colour, so that both
// smoother paths are covered.
std::vector<PressureLink> links_of(const FvMesh& m) {
  std::vector<PressureLink> links = testing::wall_row_links(m);
  links.push_back({m.cell(10, 5), m.cell(12, 5), 0.7});
  links.push_back({m.cell(20, 7), m.cell(20, 9), 0.4});
  return links;
}

std::vector<double> right_hand_side(const FvMesh& m) {
  std::vector<double> b(m.cells());
  double sum = 0;
  for (int c = 0; c < m.cells(); ++c) sum += b[c] = m.volume[c] * std::cos(3 * m.xc[c]) * std::sin(4 * m.yc[c]);
  for (double& v : b) v -= sum / m.cells();
  return b;
}

class Threads : public ::testing::Test {
 protected:
  void TearDown() override { set_compute_threads(1); }
};

TEST_F(Threads, MultigridVcycleAndOperatorAreBitForBit) {
  const FvMesh m = stretched_mesh();
  const std::vector<double> r = right_hand_side(m);
  for (bool with_links : {false, true}) {
    Multigrid mg;
    mg.set_operator(m, with_links ? links_of(m) : std::vector<PressureLink>{});
    ASSERT_GE(mg.levels(), 3);
    set_compute_threads(1);
    std::vector<double> z1, y1, z, y;
    mg.precondition(r, z1);
    mg.apply(z1, y1);
    for (int threads : {2, 3}) {
      set_compute_threads(threads);
      mg.precondition(r, z);
      mg.apply(z1, y);
      ASSERT_EQ(z.size(), z1.size());
      for (std::size_t k = 0; k < z.size(); ++k) {
        ASSERT_EQ(z[k], z1[k]) << "V-cycle, cell " << k << ", " << threads << " threads, links " << with_links;
        ASSERT_EQ(y[k], y1[k]) << "operator, cell " << k << ", " << threads << " threads, links " << with_links;
      }
    }
  }
}

TEST_F(Threads, ConjugateGradientsAgreeWithinTheTolerance) {
  const FvMesh m = stretched_mesh();
  const std::vector<double> b = right_hand_side(m);
  const double tolerance = 1e-9;
  std::vector<std::vector<double>> x(4);
  std::vector<int> iterations(4);
  for (int threads : {1, 2, 3}) {
    set_compute_threads(threads);
    PressureSolver s({PressureMethod::ConjugateGradientMultigrid, tolerance, 500});
    s.set_operator(m, links_of(m));
    x[threads].assign(m.cells(), 0.0);
    const PressureSolveReport rep = s.solve(b, x[threads], 0);
    EXPECT_TRUE(rep.converged);
    iterations[threads] = rep.iterations;
  }
  // Both solutions are within the tolerance of the exact one: their
  // difference is of the order of the tolerance times the solution.
  double diff = 0, size = 0;
  for (int c = 0; c < m.cells(); ++c)
    diff = std::max(diff, std::abs(x[2][c] - x[1][c])), size = std::max(size, std::abs(x[1][c]));
  EXPECT_GT(size, 0.0);
  EXPECT_LT(diff, 1e3 * tolerance * size);
  EXPECT_LE(std::abs(iterations[2] - iterations[1]), 1);
  // The blocks of the dot products do not depend on how many threads share them.
  EXPECT_EQ(iterations[3], iterations[2]);
  for (int c = 0; c < m.cells(); ++c) ASSERT_EQ(x[3][c], x[2][c]) << "cell " << c;
}

TEST_F(Threads, ImplicitPredictorComponentsAreBitForBit) {
  FlowProperties props;
  props.density = 1.0, props.kinematic_viscosity = 1e-3;
  AleFlowSolver s(testing::rectangle(30, 22, 0.05, 1.05, 0.0, 1.0), Geometry::Axisymmetric, props);
  Boundaries& bc = s.boundaries();
  bc[Side::West].kind = BoundaryKind::Axis;
  for (Side side : {Side::East, Side::South, Side::North}) bc[side].kind = BoundaryKind::FarField;
  const FvMesh& m = s.mesh();
  std::vector<double> u0(m.cells()), v0(m.cells());
  for (int c = 0; c < m.cells(); ++c) u0[c] = -3 * (m.yc[c] - 0.5), v0[c] = 3 * (m.xc[c] - 0.5) + 1.0;
  s.initialise(u0, v0);
  std::vector<double> ru(m.cells()), rv(m.cells());
  for (int c = 0; c < m.cells(); ++c) ru[c] = m.volume[c] * std::cos(7.0 * c), rv[c] = m.volume[c] * std::sin(3.0 * c);
  ImplicitMomentum im;
  im.assemble(m, props.kinematic_viscosity, s.stable_dt(20.0), s.flux());
  for (double tolerance : {1e-3, 1e-12}) {
    set_compute_threads(1);
    std::vector<double> du1, dv1, du, dv;
    const ImplicitSolveReport one = im.solve(ru, rv, du1, dv1, tolerance, 400);
    set_compute_threads(2);
    const ImplicitSolveReport two = im.solve(ru, rv, du, dv, tolerance, 400);
    EXPECT_GT(one.sweeps, 2);
    EXPECT_EQ(two.sweeps, one.sweeps);
    EXPECT_EQ(two.change, one.change);
    for (int c = 0; c < m.cells(); ++c) {
      ASSERT_EQ(du[c], du1[c]) << "cell " << c;
      ASSERT_EQ(dv[c], dv1[c]) << "cell " << c;
    }
  }
}

TEST(ThreadCount, ResolvesZeroToTheAvailableCoresAndHonoursOmpNumThreads) {
  const char* had = std::getenv("OMP_NUM_THREADS");
  const std::string saved = had ? had : "";
  ::unsetenv("OMP_NUM_THREADS");
  EXPECT_EQ(resolve_threads(0), available_cores());
  EXPECT_EQ(resolve_threads(3), 3);
  ::setenv("OMP_NUM_THREADS", "1", 1);
  EXPECT_EQ(resolve_threads(0), 1);
  EXPECT_EQ(resolve_threads(4), 1);
  ::setenv("OMP_NUM_THREADS", "junk", 1);
  EXPECT_EQ(resolve_threads(2), 2);
  if (had) ::setenv("OMP_NUM_THREADS", saved.c_str(), 1);
  else
    ::unsetenv("OMP_NUM_THREADS");
}

}  // namespace
}  // namespace cosim::flow
