// The implicit predictor's linear system (implicit_momentum.hpp): the line
// Gauss–Seidel sweeps must converge to the solution of
//   (V - dt J) du = r,
// J the first-order upwind convection by the relative flux, the two-point
// viscous coefficient and the hoop term, here assembled independently from
// its definition as a sparse matrix and solved by sparse LU. At CFL 50 on a
// warped axisymmetric grid with a rotational, divergence-free flux.
#include "cosim/flow/ale_solver.hpp"
#include "cosim/flow/implicit_momentum.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <cmath>

namespace cosim::flow {
namespace {

StructuredGrid warped(int ni, int nj) {
  return testing::rectangle(ni, nj, 0.0, 1.0, 0.0, 1.0, [](double s, double t, double& x, double& y) {
    x = 0.05 + s + 0.08 * std::sin(M_PI * t) * s;
    y = t + 0.06 * std::sin(2 * M_PI * s) * t * (1 - t);
  });
}

// Row c of V - dt J applied to unknowns, from the face definitions.
Eigen::SparseMatrix<double> reference_operator(const FvMesh& m, double nu, double dt, const std::vector<double>& F,
                                               bool radial) {
  std::vector<Eigen::Triplet<double>> t;
  for (int c = 0; c < m.cells(); ++c) {
    t.emplace_back(c, c, m.volume[c]);
    if (radial && m.geometry == Geometry::Axisymmetric) t.emplace_back(c, c, dt * nu * m.wedge[c] / m.xc[c]);
  }
  for (int f = 0; f < m.faces(); ++f) {
    const int a = m.minus[f], b = m.plus[f];
    const double d = nu * m.normal_coeff[f];
    if (a >= 0 && b >= 0) {
      // Convective transfer of the upwind value, a -> b for F > 0.
      const int up = F[f] >= 0 ? a : b;
      t.emplace_back(a, up, dt * F[f]), t.emplace_back(b, up, -dt * F[f]);
      t.emplace_back(a, a, dt * d), t.emplace_back(a, b, -dt * d);
      t.emplace_back(b, b, dt * d), t.emplace_back(b, a, -dt * d);
    } else {
      const int c = a >= 0 ? a : b;
      const double outflow = (a >= 0 ? 1.0 : -1.0) * F[f];
      t.emplace_back(c, c, dt * (std::max(outflow, 0.0) + d));
    }
  }
  Eigen::SparseMatrix<double> A(m.cells(), m.cells());
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

TEST(ImplicitMomentum, LineSweepsConvergeToTheSparseLuSolutionAtCfl50) {
  const int ni = 24, nj = 18;
  FlowProperties props;
  props.density = 1.0, props.kinematic_viscosity = 1e-3;
  AleFlowSolver s(warped(ni, nj), Geometry::Axisymmetric, props);
  Boundaries& bc = s.boundaries();
  bc[Side::West].kind = BoundaryKind::Axis;
  for (Side side : {Side::East, Side::South, Side::North}) bc[side].kind = BoundaryKind::FarField;
  const FvMesh& m = s.mesh();
  // A vortex plus a stream: projected to a divergence-free flux by initialise().
  std::vector<double> u0(m.cells()), v0(m.cells());
  for (int c = 0; c < m.cells(); ++c) {
    const double x = m.xc[c] - 0.5, y = m.yc[c] - 0.5;
    u0[c] = -3 * y, v0[c] = 3 * x + 1.0;
  }
  s.initialise(u0, v0);
  const std::vector<double>& F = s.flux();
  const double nu = props.kinematic_viscosity, dt = s.stable_dt(50.0);

  std::vector<double> ru(m.cells()), rv(m.cells());
  for (int c = 0; c < m.cells(); ++c) ru[c] = m.volume[c] * std::cos(7.0 * c), rv[c] = m.volume[c] * std::sin(3.0 * c);
  ImplicitMomentum im;
  im.assemble(m, nu, dt, F);
  std::vector<double> du, dv;
  ImplicitSolveReport r = im.solve(ru, rv, du, dv, 1e-13, 400);
  EXPECT_LT(r.change, 1e-13);

  for (bool radial : {true, false}) {
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(reference_operator(m, nu, dt, F, radial));
    ASSERT_EQ(lu.info(), Eigen::Success);
    const std::vector<double>& rhs = radial ? ru : rv;
    Eigen::VectorXd x = lu.solve(Eigen::Map<const Eigen::VectorXd>(rhs.data(), m.cells()));
    const std::vector<double>& got = radial ? du : dv;
    double err = 0, size = 0;
    for (int c = 0; c < m.cells(); ++c)
      err = std::max(err, std::abs(got[c] - x[c])), size = std::max(size, std::abs(x[c]));
    std::printf("implicit predictor, %s component: %d sweeps, max |du - LU| / max |du| = %.2e\n",
                radial ? "radial" : "axial", r.sweeps, err / size);
    EXPECT_LT(err / size, 1e-11);
  }
}

}  // namespace
}  // namespace cosim::flow
