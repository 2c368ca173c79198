// Plane Poiseuille and Hagen–Poiseuille flow (docs/validation.md §2): the
// steady profile is reached and its error falls at second order.
//   plane:  u(y) = 4 U y (H - y) / H^2            (channel of height H)
//   pipe:   v(r) = 2 V (1 - r^2 / R^2)            (mean axial velocity V)
// Walls no-slip; the inlet and outlet carry the exact profile; pressure is
// Neumann everywhere and must come out linear.
#include "cosim/flow/ale_solver.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cosim::flow {
namespace {

struct Errors {
  double l2 = 0, linf = 0, dpdx = 0;
};

// Runs to a steady state; returns the velocity error relative to the peak velocity.
Errors plane_poiseuille(int n, Predictor predictor, double cfl) {
  const double H = 1.0, L = 1.0, U = 1.0, nu = 0.5, rho = 1.0;
  FlowProperties props;
  props.density = rho, props.kinematic_viscosity = nu;
  props.pressure.method = PressureMethod::ConjugateGradientMultigrid;
  props.predictor = predictor;
  AleFlowSolver s(testing::rectangle(n, n, 0.0, L, 0.0, H), Geometry::Planar, props);
  auto exact = [&](double y) { return 4 * U * y * (H - y) / (H * H); };
  Boundaries& bc = s.boundaries();
  bc[Side::South].kind = bc[Side::North].kind = BoundaryKind::Wall;
  bc[Side::West].kind = bc[Side::East].kind = BoundaryKind::FarField;
  const FvMesh& m = s.mesh();
  for (Side side : {Side::West, Side::East})
    for (int k = 0; k < n; ++k) bc[side].u[k] = exact(m.fy[m.boundary_face(side, k)]);
  std::vector<double> u0(m.cells()), v0(m.cells(), 0.0);
  for (int c = 0; c < m.cells(); ++c) u0[c] = exact(m.yc[c]);
  s.initialise(u0, v0);
  while (s.time() < 1.5 * H * H / nu) s.advance(s.stable_dt(cfl));
  Errors e;
  double vol = 0;
  for (int c = 0; c < m.cells(); ++c) {
    double d = std::abs(s.u()[c] - exact(m.yc[c])) / (U * 1.5);
    e.linf = std::max({e.linf, d, std::abs(s.v()[c]) / U});
    e.l2 += d * d * m.volume[c], vol += m.volume[c];
  }
  e.l2 = std::sqrt(e.l2 / vol);
  // Pressure gradient from the middle cells against -8 mu U / H^2... (dp/dx = -8 rho nu U / H^2).
  int jm = n / 2, i1 = n / 4, i2 = 3 * n / 4;
  e.dpdx = (s.p()[m.cell(i2, jm)] - s.p()[m.cell(i1, jm)]) / (m.xc[m.cell(i2, jm)] - m.xc[m.cell(i1, jm)]);
  e.dpdx /= -8 * rho * nu * U / (H * H);
  return e;
}

Errors hagen_poiseuille(int n, Predictor predictor, double cfl) {
  const double R = 1.0, L = 1.0, V = 1.0, nu = 0.5, rho = 1.0;
  FlowProperties props;
  props.density = rho, props.kinematic_viscosity = nu;
  props.pressure.method = PressureMethod::ConjugateGradientMultigrid;
  props.predictor = predictor;
  AleFlowSolver s(testing::rectangle(n, n, 0.0, R, 0.0, L), Geometry::Axisymmetric, props);
  auto exact = [&](double r) { return 2 * V * (1 - r * r / (R * R)); };
  Boundaries& bc = s.boundaries();
  bc[Side::West].kind = BoundaryKind::Axis;
  bc[Side::East].kind = BoundaryKind::Wall;
  bc[Side::South].kind = bc[Side::North].kind = BoundaryKind::FarField;
  const FvMesh& m = s.mesh();
  for (Side side : {Side::South, Side::North})
    for (int k = 0; k < n; ++k) bc[side].v[k] = exact(m.fx[m.boundary_face(side, k)]);
  std::vector<double> u0(m.cells(), 0.0), v0(m.cells());
  for (int c = 0; c < m.cells(); ++c) v0[c] = exact(m.xc[c]);
  s.initialise(u0, v0);
  while (s.time() < 1.0 * R * R / nu) s.advance(s.stable_dt(cfl));
  Errors e;
  double vol = 0;
  for (int c = 0; c < m.cells(); ++c) {
    double d = std::abs(s.v()[c] - exact(m.xc[c])) / (2 * V);
    e.linf = std::max({e.linf, d, std::abs(s.u()[c]) / V});
    e.l2 += d * d * m.volume[c], vol += m.volume[c];
  }
  e.l2 = std::sqrt(e.l2 / vol);
  int im = n / 2, j1 = n / 4, j2 = 3 * n / 4;
  e.dpdx = (s.p()[m.cell(im, j2)] - s.p()[m.cell(im, j1)]) / (m.yc[m.cell(im, j2)] - m.yc[m.cell(im, j1)]);
  e.dpdx /= -8 * rho * nu * V / (R * R);  // dp/dy = -8 mu V / R^2
  return e;
}

void check_order(const char* name, Errors (*run)(int, Predictor, double), Predictor predictor = Predictor::Heun,
                 double cfl = 0.5) {
  Errors coarse = run(8, predictor, cfl), mid = run(16, predictor, cfl), fine = run(32, predictor, cfl);
  double order_l2 = std::log2(mid.l2 / fine.l2), order_inf = std::log2(mid.linf / fine.linf);
  std::printf(
      "%s: L2 error %.3e %.3e %.3e (order %.2f), Linf %.3e %.3e %.3e (order %.2f), "
      "pressure gradient / exact %.5f %.5f %.5f\n",
      name, coarse.l2, mid.l2, fine.l2, order_l2, coarse.linf, mid.linf, fine.linf, order_inf, coarse.dpdx, mid.dpdx,
      fine.dpdx);
  EXPECT_GT(order_l2, 1.8);
  EXPECT_GT(std::log2(coarse.l2 / mid.l2), 1.8);
  EXPECT_LT(fine.linf, 2e-3);
  EXPECT_NEAR(fine.dpdx, 1.0, 5e-3);
}

TEST(Poiseuille, PlaneChannelSecondOrder) { check_order("plane Poiseuille", plane_poiseuille); }
TEST(Poiseuille, HagenPoiseuillePipeSecondOrder) { check_order("Hagen-Poiseuille", hagen_poiseuille); }
// The implicit predictor's steady state does not depend on its first-order
// operator (deferred correction): the same profiles and orders at CFL 5.
TEST(Poiseuille, PlaneChannelImplicitPredictorCfl5) {
  check_order("plane Poiseuille, implicit CFL 5", plane_poiseuille, Predictor::Implicit, 5.0);
}
TEST(Poiseuille, HagenPoiseuillePipeImplicitPredictorCfl5) {
  check_order("Hagen-Poiseuille, implicit CFL 5", hagen_poiseuille, Predictor::Implicit, 5.0);
}

}  // namespace
}  // namespace cosim::flow
