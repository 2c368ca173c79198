// Metrics on the wedge and the geometric conservation law: uniform flow on a
// smoothly, randomly moving grid stays uniform to 1e-12 (docs/validation.md §1).
#include "cosim/flow/ale_solver.hpp"
#include "cosim/flow/grid_motion.hpp"
#include "cosim/grid/c_grid.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <random>

namespace cosim::flow {
namespace {

using testing::rectangle;

// A smooth random displacement field: a few Fourier modes with random phases,
// amplitudes and frequencies; the radial part vanishes on the axis (s = 0).
struct RandomMotion {
  struct Mode {
    double kx, ky, phase_x, phase_y, omega, ax, ay;
  };
  std::vector<Mode> modes;
  explicit RandomMotion(unsigned seed, double amplitude) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0, 1);
    for (int k = 0; k < 4; ++k)
      modes.push_back({1.0 + 2 * u(gen), 1.0 + 2 * u(gen), 6.28 * u(gen), 6.28 * u(gen), 2 + 6 * u(gen),
                       amplitude * (u(gen) - 0.5), amplitude * (u(gen) - 0.5)});
  }
  StructuredGrid at(const StructuredGrid& base, double t, bool keep_axis) const {
    StructuredGrid g = base;
    for (int i = 0; i <= g.ni; ++i)
      for (int j = 0; j <= g.nj; ++j) {
        double s = double(i) / g.ni, r = double(j) / g.nj, dx = 0, dy = 0;
        for (const Mode& m : modes) {
          double shape = std::sin(m.kx * M_PI * s + m.phase_x) * std::sin(m.ky * M_PI * r + m.phase_y);
          dx += m.ax * shape * std::sin(m.omega * t), dy += m.ay * shape * std::cos(m.omega * t);
        }
        g.X(i, j) += keep_axis ? dx * s : dx;
        g.Y(i, j) += dy;
      }
    return g;
  }
};

TEST(Metrics, WedgeDivergenceTheoremAndPappus) {
  StructuredGrid g = RandomMotion(3, 0.04).at(rectangle(12, 10, 0.0, 1.0, -0.5, 0.5), 0.3, true);
  FvMesh m = build_mesh(g, Geometry::Axisymmetric);
  double total = 0;
  for (int c = 0; c < m.cells(); ++c) {
    int f[4];
    m.cell_faces(c, f);
    double sx = -m.sx[f[0]] + m.sx[f[1]] - m.sx[f[2]] + m.sx[f[3]];
    double sy = -m.sy[f[0]] + m.sy[f[1]] - m.sy[f[2]] + m.sy[f[3]];
    double area = m.volume[c] / m.xc[c];  // Pappus
    EXPECT_NEAR(sx, area, 1e-15);
    EXPECT_NEAR(sy, 0.0, 1e-15);
    EXPECT_NEAR(m.wedge[c], area, 1e-15);
    total += m.volume[c];
  }
  // The boundary of the perturbed unit square is unchanged at its corners only,
  // so compare the undisturbed grid with the exact half-square moment r^2/2.
  FvMesh plain = build_mesh(rectangle(12, 10, 0.0, 1.0, -0.5, 0.5), Geometry::Axisymmetric);
  double plain_total = 0;
  for (double v : plain.volume) plain_total += v;
  EXPECT_NEAR(plain_total, 0.5, 1e-14);
  EXPECT_GT(total, 0);
}

TEST(GridMotion, SweptVolumesCloseEveryCell) {
  for (Geometry geo : {Geometry::Axisymmetric, Geometry::Planar}) {
    RandomMotion motion(7, 0.05);
    StructuredGrid base = rectangle(10, 9, 0.0, 1.0, 0.0, 1.0);
    StructuredGrid a = motion.at(base, 0.1, true), b = motion.at(base, 0.17, true);
    std::vector<double> swept = swept_face_volumes(a, b, geo);
    FvMesh ma = build_mesh(a, geo), mb = build_mesh(b, geo);
    for (int c = 0; c < ma.cells(); ++c) {
      int f[4];
      ma.cell_faces(c, f);
      double sum = -swept[f[0]] + swept[f[1]] - swept[f[2]] + swept[f[3]];
      EXPECT_NEAR(sum, mb.volume[c] - ma.volume[c], 1e-16);
    }
  }
}

// The C-grid translated rigidly with the canopy (the grid update takes no
// sweep): every face's grid flux G = swept volume / dt is the translation's
// flux V S_y, and the axis faces sweep nothing, up to the rounding of the
// 30 m coordinates over dt.
TEST(GridMotion, RigidTranslationOfTheCGridSweepsTheTranslationFlux) {
  grid::GridSettings settings;
  grid::CGrid cgrid(settings);
  Meridian m;
  const int n = 25;
  for (int k = 0; k < n; ++k) {  // a C-9-like cap of 2.13 m arc length, 60 deg half-angle
    const double a = (M_PI / 3) * k / (n - 1), R = 2.1336 / (M_PI / 3);
    m.r.push_back(R * std::sin(a)), m.y.push_back(R * std::cos(a));
  }
  m.r.front() = 0.0;
  ASSERT_TRUE(cgrid.generate(m, -3.7).converged);
  const double dt = 1e-4, speed = -5.5, shift = speed * dt;
  for (double& y : m.y) y += shift;
  const grid::SolveReport r = cgrid.update(m, -3.7 + shift);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 0);  // the translated grid already solves the equations
  const FvMesh mesh = build_mesh(cgrid.grid(), Geometry::Axisymmetric);
  const std::vector<double> swept = swept_face_volumes(cgrid.previous(), cgrid.grid(), Geometry::Axisymmetric);
  double worst = 0.0, scale = 0.0;
  for (int f = 0; f < mesh.faces(); ++f) scale = std::max(scale, std::abs(speed * mesh.sy[f]));
  for (int f = 0; f < mesh.faces(); ++f) worst = std::max(worst, std::abs(swept[f] / dt - speed * mesh.sy[f]));
  EXPECT_LT(worst, 1e-9 * scale);
  for (int j = 0; j < mesh.nj; ++j) {
    EXPECT_EQ(swept[mesh.boundary_face(Side::West, j)], 0.0);
    EXPECT_EQ(swept[mesh.boundary_face(Side::East, j)], 0.0);
  }
}

// Uniform axial flow (axisymmetric) or uniform oblique flow (planar) with
// prescribed far-field values on every non-axis side.
double uniform_flow_error(Geometry geo, PressureMethod method, Predictor predictor = Predictor::Heun, double cfl = 0.5,
                          TimeScheme scheme = TimeScheme::Euler, double pressure_tolerance = 1e-9) {
  const double U = geo == Geometry::Planar ? 0.7 : 0.0, V = 1.3;
  RandomMotion motion(11, 0.06);
  StructuredGrid base = rectangle(16, 14, 0.0, 1.0, 0.0, 1.0);
  FlowProperties props;
  props.density = 1.2, props.kinematic_viscosity = 0.01, props.pressure.method = method;
  props.predictor = predictor;
  props.time_scheme = scheme;
  props.pressure.tolerance = pressure_tolerance;
  AleFlowSolver s(motion.at(base, 0.0, true), geo, props);
  for (int k = 0; k < 4; ++k) {
    BoundarySide& b = s.boundaries().sides[k];
    b.kind = BoundaryKind::FarField;
    std::fill(b.u.begin(), b.u.end(), U), std::fill(b.v.begin(), b.v.end(), V);
  }
  if (geo == Geometry::Axisymmetric) s.boundaries()[Side::West].kind = BoundaryKind::Axis;
  const int nc = s.mesh().cells();
  s.initialise(std::vector<double>(nc, U), std::vector<double>(nc, V));
  double t = 0;
  for (int n = 0; n < 60; ++n) {
    double dt = s.stable_dt(cfl);
    t += dt;
    s.move_grid(motion.at(base, t, true));
    s.advance(dt);
  }
  double err = 0;
  for (int c = 0; c < nc; ++c)
    err = std::max({err, std::abs(s.u()[c] - U), std::abs(s.v()[c] - V), std::abs(s.p()[c]) / (1.2 * V * V)});
  return err;
}

TEST(GeometricConservationLaw, UniformFlowStaysUniformOnRandomlyMovingGrid) {
  for (Geometry geo : {Geometry::Axisymmetric, Geometry::Planar})
    for (PressureMethod method : {PressureMethod::ConjugateGradientIC, PressureMethod::ConjugateGradientMultigrid}) {
      double err = uniform_flow_error(geo, method);
      RecordProperty(geo == Geometry::Planar ? "planar_error" : "axisymmetric_error", std::to_string(err));
      std::printf("GCL %s: max deviation from uniform flow %.3e\n", geo == Geometry::Planar ? "planar" : "axisymmetric",
                  err);
      EXPECT_LT(err, 1e-12);
    }
}

// The implicit predictor at CFL 5: both sides of its system vanish for a
// uniform field (implicit_momentum.hpp), so the GCL holds at any step.
TEST(GeometricConservationLaw, ImplicitPredictorKeepsUniformFlowAtCfl5) {
  for (Geometry geo : {Geometry::Axisymmetric, Geometry::Planar}) {
    double err = uniform_flow_error(geo, PressureMethod::ConjugateGradientMultigrid, Predictor::Implicit, 5.0);
    std::printf("GCL implicit CFL 5 %s: max deviation from uniform flow %.3e\n",
                geo == Geometry::Planar ? "planar" : "axisymmetric", err);
    EXPECT_LT(err, 1e-12);
  }
}

// BDF2 at CFL 5: the grid flux of each step is the BDF2 combination of the
// two steps' swept volumes, G* = (a0 dV^{n+1} - a2 dV^n) / dt, so its sum over
// a cell is the BDF2 rate of the cell's volume (time_scheme.hpp) and a uniform
// field stays uniform; the CFL-limited steps vary, so the variable-step weights
// take part. Pressure tolerance 1e-13: the divergence a projection leaves
// (below the tolerance the CG does not iterate) enters the conservative
// convection as u div(F), and the extrapolation (1 + w) F^n - w F^{n-1} feeds
// it back with a gain above 1, so that with the default 1e-9 the deviation
// settles at that tolerance (5e-9 after 60 steps, also on a grid at rest)
// rather than at round-off (docs/validation.md §10).
TEST(GeometricConservationLaw, Bdf2KeepsUniformFlowAtCfl5) {
  for (Geometry geo : {Geometry::Axisymmetric, Geometry::Planar}) {
    double err = uniform_flow_error(geo, PressureMethod::ConjugateGradientMultigrid, Predictor::Implicit, 5.0,
                                    TimeScheme::Bdf2, 1e-13);
    std::printf("GCL BDF2 CFL 5 %s: max deviation from uniform flow %.3e\n",
                geo == Geometry::Planar ? "planar" : "axisymmetric", err);
    EXPECT_LT(err, 1e-12);
  }
}

}  // namespace
}  // namespace cosim::flow
