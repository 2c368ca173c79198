// The multigrid V-cycle as CG needs it: a symmetric operator z = M r (the
// restriction the transpose of the prolongation, the post-smoother the
// pre-smoother's blocks in reverse order), on grids whose odd and even line
// counts give every end case of the transfers and the smoother's groups.
#include "cosim/flow/multigrid.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace cosim::flow {
namespace {

FvMesh stretched(int ni, int nj) { return testing::stretched_wall_mesh(ni, nj); }

// A baffle's links and one between cells of one colour.
std::vector<PressureLink> baffle_links(const FvMesh& m) {
  std::vector<PressureLink> links = testing::wall_row_links(m);
  links.push_back({m.cell(3, 4), m.cell(5, 4), 0.7});
  return links;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

double norm(const std::vector<double>& a) { return std::sqrt(dot(a, a)); }

// <M a, b> = <a, M b> for random a, b, to rounding: relative to |M a| |b|
// (Cauchy-Schwarz's bound on either side), a few hundred roundings of the
// cycle's sums.
TEST(Multigrid, VcycleIsASymmetricOperatorOnOddAndEvenGrids) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const int sizes[][2] = {{98, 60}, {61, 46}, {41, 37}, {33, 18}, {20, 21}};
  for (const auto& size : sizes)
    for (bool with_links : {false, true}) {
      const FvMesh m = stretched(size[0], size[1]);
      Multigrid mg;
      mg.set_operator(m, with_links ? baffle_links(m) : std::vector<PressureLink>{});
      ASSERT_GE(mg.levels(), 2) << size[0] << " x " << size[1];
      for (int trial = 0; trial < 3; ++trial) {
        std::vector<double> a(m.cells()), b(m.cells()), ma, mb;
        for (double& v : a) v = uniform(rng);
        for (double& v : b) v = uniform(rng);
        mg.precondition(a, ma), mg.precondition(b, mb);
        const double scale = std::max(norm(ma) * norm(b), norm(a) * norm(mb));
        EXPECT_LT(std::abs(dot(ma, b) - dot(a, mb)), 1e-12 * scale)
            << size[0] << " x " << size[1] << ", links " << with_links << ", trial " << trial;
        // and positive definite, as CG needs: <M a, a> > 0
        EXPECT_GT(dot(ma, a), 0.0) << size[0] << " x " << size[1] << ", links " << with_links;
      }
    }
}

// One V-cycle is a good approximate inverse: applied as a stationary
// iteration x += M (b - A x) it contracts the residual of the Laplacian-like
// operator by a factor well below one per cycle on every grid (with the
// transfers or the smoother's end lines wrong, the factor approaches 1 or
// exceeds it).
TEST(Multigrid, VcycleContractsTheResidual) {
  const int sizes[][2] = {{98, 60}, {61, 46}, {33, 18}};
  for (const auto& size : sizes) {
    const FvMesh m = stretched(size[0], size[1]);
    Multigrid mg;
    mg.set_operator(m);
    std::vector<double> b(m.cells()), x(m.cells(), 0.0), r, z, ax;
    double sum = 0;
    for (int c = 0; c < m.cells(); ++c) sum += b[c] = m.volume[c] * std::cos(3 * m.xc[c]) * std::sin(4 * m.yc[c]);
    for (double& v : b) v -= sum / m.cells();
    double first = 0, last = 0;
    for (int cycle = 0; cycle < 6; ++cycle) {
      mg.apply(x, ax);
      r = b;
      for (std::size_t k = 0; k < r.size(); ++k) r[k] -= ax[k];
      (cycle == 0 ? first : last) = norm(r);
      mg.precondition(r, z);
      for (std::size_t k = 0; k < x.size(); ++k) x[k] += z[k];
    }
    const double factor = std::pow(last / first, 1.0 / 5);
    EXPECT_LT(factor, 0.5) << size[0] << " x " << size[1];
    std::printf("%d x %d: residual contraction %.3f per V-cycle\n", size[0], size[1], factor);
  }
}

}  // namespace
}  // namespace cosim::flow
