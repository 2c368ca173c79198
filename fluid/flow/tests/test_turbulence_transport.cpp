// The Spalart–Allmaras transport step (turbulence_transport.hpp) against
// exact discrete properties: a uniform nu~ stays uniform on a moving grid
// (the GCL, with no source where there is no shear and no wall), diffusion in
// a closed box conserves sum V nu~ but for the c_b2 source it adds exactly,
// nu~ stays non-negative next to a wall under shear, and a negative nu~ stops
// the step with the step and the cell named.
#include "cosim/flow/divergence_guard.hpp"
#include "cosim/flow/gradients.hpp"
#include "cosim/flow/grid_motion.hpp"
#include "cosim/flow/turbulence_transport.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cosim::flow {
namespace {

Boundaries boundaries_of(const FvMesh& m, BoundaryKind kind) {
  Boundaries bc;
  bc.resize(m);
  for (BoundarySide& s : bc.sides) s.kind = kind;
  return bc;
}

TEST(SaTransport, UniformFieldStaysUniformOnAMovingGrid) {
  const int ni = 12, nj = 10;
  const StructuredGrid before = testing::rectangle(ni, nj, 0.5, 1.5, 0.0, 1.0);
  const StructuredGrid after =
      testing::rectangle(ni, nj, 0.5, 1.5, 0.0, 1.0, [](double s, double t, double& x, double& y) {
        x = 0.5 + s + 0.04 * std::sin(M_PI * s) * std::sin(M_PI * t);
        y = t + 0.03 * std::sin(2 * M_PI * s) * t * (1 - t);
      });
  const FvMesh m0 = build_mesh(before, Geometry::Axisymmetric), m1 = build_mesh(after, Geometry::Axisymmetric);
  const Boundaries bc = boundaries_of(m1, BoundaryKind::FarField);
  const double nu = 1e-3, dt = 0.01;
  TurbulenceSettings settings;
  settings.model = TurbulenceModel::SpalartAllmaras;
  settings.tolerance = 1e-14;
  SaTransport sa(settings);
  sa.update_distance(after, m1, bc);  // no wall: no destruction
  // The air at rest: the relative flux is minus the grid's.
  std::vector<double> rel = swept_face_volumes(before, after, Geometry::Axisymmetric);
  for (double& g : rel) g = -g / dt;
  const std::vector<double> vorticity(m1.cells(), 0.0);
  std::vector<double> nu_tilde(m1.cells(), sa.freestream(nu));
  sa.advance(m1, bc, nu, dt, m0.volume, rel, vorticity, nu_tilde, 1, dt);
  for (int c = 0; c < m1.cells(); ++c) EXPECT_NEAR(nu_tilde[c], sa.freestream(nu), 1e-14) << "cell " << c;
}

TEST(SaTransport, ClosedBoxConservesButForTheCb2Source) {
  const FvMesh m = build_mesh(testing::rectangle(10, 8, 0.0, 1.0, 0.0, 1.0), Geometry::Planar);
  const Boundaries bc = boundaries_of(m, BoundaryKind::Symmetry);  // no flux of nu~ through any side
  const double nu = 1e-3, dt = 0.05;
  TurbulenceSettings settings;
  settings.model = TurbulenceModel::SpalartAllmaras;
  settings.tolerance = 1e-15, settings.max_sweeps = 2000;
  SaTransport sa(settings);
  sa.update_distance(testing::rectangle(10, 8, 0.0, 1.0, 0.0, 1.0), m, bc);
  std::vector<double> nu_tilde(m.cells()), before;
  for (int c = 0; c < m.cells(); ++c) nu_tilde[c] = 1e-3 * (1.0 + m.xc[c] * m.xc[c] + 0.5 * std::sin(3 * m.yc[c]));
  before = nu_tilde;
  // The c_b2 source from the gradient of nu~^n (zero-gradient side values).
  std::vector<double> faces(m.faces(), 0.0), gx, gy;
  for (int f = 0; f < m.faces(); ++f)
    if (m.minus[f] < 0 || m.plus[f] < 0) faces[f] = nu_tilde[m.inner_cell(f)];
  gauss_gradient(m, nu_tilde, faces, gx, gy);
  double total_before = 0, source = 0, total_after = 0;
  const physics::SpalartAllmarasConstants k;
  for (int c = 0; c < m.cells(); ++c) {
    total_before += m.volume[c] * before[c];
    source += dt * m.volume[c] * k.c_b2 / k.sigma * (gx[c] * gx[c] + gy[c] * gy[c]);
  }
  const std::vector<double> vorticity(m.cells(), 0.0), rel(m.faces(), 0.0);
  sa.advance(m, bc, nu, dt, m.volume, rel, vorticity, nu_tilde, 1, dt);
  for (int c = 0; c < m.cells(); ++c) total_after += m.volume[c] * nu_tilde[c];
  EXPECT_GT(source, 0.0);
  EXPECT_NEAR(total_after, total_before + source, 1e-12 * total_before);
}

TEST(SaTransport, StaysNonNegativeBesideAWallUnderShear) {
  const StructuredGrid g = testing::rectangle(16, 12, 0.2, 1.2, 0.0, 1.0, [](double s, double t, double& x, double& y) {
    x = 0.2 + s, y = (std::exp(4 * t) - 1) / (std::exp(4.0) - 1);  // thin cells at the wall y = 0
  });
  const FvMesh m = build_mesh(g, Geometry::Axisymmetric);
  Boundaries bc = boundaries_of(m, BoundaryKind::FarField);
  bc[Side::South].kind = BoundaryKind::Wall;
  const double nu = 1.5e-5, dt = 0.02;
  TurbulenceSettings settings;
  settings.model = TurbulenceModel::SpalartAllmaras;
  SaTransport sa(settings);
  sa.update_distance(g, m, bc);
  for (int c = 0; c < m.cells(); ++c) EXPECT_NEAR(sa.distance()[c], m.yc[c], 1e-14);
  // Two strong shear layers, u_r = tanh(20 (y - 0.5)) and u_y = 5 tanh(30 (y - 0.3))
  // (Omega = |du_r/dy|), and a nu~ that varies by orders of magnitude.
  std::vector<double> vorticity(m.cells()), nu_tilde(m.cells());
  for (int c = 0; c < m.cells(); ++c) {
    vorticity[c] = 20.0 / std::pow(std::cosh(20 * (m.yc[c] - 0.5)), 2);
    nu_tilde[c] = 1e-3 * std::exp(-20 * std::pow(m.yc[c] - 0.4, 2)) + 1e-9;
  }
  std::vector<double> rel(m.faces(), 0.0);
  for (int step = 1; step <= 20; ++step) {
    const TurbulenceReport r = sa.advance(m, bc, nu, dt, m.volume, rel, vorticity, nu_tilde, step, step * dt);
    EXPECT_GT(r.max_eddy_viscosity_ratio, 0.0);
    for (double x : nu_tilde) ASSERT_GE(x, 0.0) << "step " << step;
  }
}

TEST(SaTransport, NegativeValueStopsTheStepNamingIt) {
  const FvMesh m = build_mesh(testing::rectangle(4, 4, 0.0, 1.0, 0.0, 1.0), Geometry::Planar);
  const Boundaries bc = boundaries_of(m, BoundaryKind::Symmetry);
  TurbulenceSettings settings;
  settings.model = TurbulenceModel::SpalartAllmaras;
  SaTransport sa(settings);
  sa.update_distance(testing::rectangle(4, 4, 0.0, 1.0, 0.0, 1.0), m, bc);
  std::vector<double> nu_tilde(m.cells(), -1e-3);
  const std::vector<double> vorticity(m.cells(), 0.0), rel(m.faces(), 0.0);
  try {
    sa.advance(m, bc, 1e-3, 0.01, m.volume, rel, vorticity, nu_tilde, 42, 0.42);
    FAIL() << "a negative nu~ was accepted";
  } catch (const DivergenceError& e) {
    EXPECT_EQ(e.step, 42);
    EXPECT_NE(std::string(e.what()).find("nu_tilde"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("step 42"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cosim::flow
