// Stokes' second problem (planar): the plate y = 0 oscillates in its own plane,
// u_wall = U cos(w t), under a fluid at rest far away. The periodic state is
// exact (Stokes 1851; Schlichting, Boundary-Layer Theory, ch. 5):
//   u(y, t) = U exp(-k y) cos(w t - k y),   k = sqrt(w / (2 nu)),   v = 0, p = 0,
// a shear wave that tests the time discretisation of the unsteady viscous
// term with nothing else in the way. Channel of 4 x 64 cells, 0 <= y <= H = 9 / k,
// 50 H long; the side and top faces carry the exact velocity. (The length keeps
// the two ends' viscous pull on the cells, nu / dx^2, far below omega: a short
// channel holds every cell near the exact wave and hides the scheme's error.)
// From the exact state at t = 0, one period in N equal steps.
#include "cosim/flow/ale_solver.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cosim::flow {
namespace {

constexpr double kU = 1.0, kOmega = 2 * M_PI, kNu = 0.01;
const double kWave = std::sqrt(kOmega / (2 * kNu));
const double kChannelLength = 50.0;  // [H]

double exact(double y, double t) { return kU * std::exp(-kWave * y) * std::cos(kOmega * t - kWave * y); }

struct Result {
  std::vector<double> u;
  double error = 0;  // L2 of u - exact / U at the end
};

Result oscillating_plate(TimeScheme scheme, int steps) {
  FlowProperties props;
  props.density = 1.0, props.kinematic_viscosity = kNu;
  props.predictor = Predictor::Implicit;
  props.time_scheme = scheme;
  props.implicit_tolerance = 1e-13;
  props.pressure.tolerance = 1e-12;
  const double H = 9.0 / kWave;
  AleFlowSolver s(testing::rectangle(4, 64, 0.0, kChannelLength * H, 0.0, H), Geometry::Planar, props);
  Boundaries& bc = s.boundaries();
  bc[Side::South].kind = BoundaryKind::Wall;
  for (Side side : {Side::West, Side::East, Side::North}) bc[side].kind = BoundaryKind::FarField;
  const FvMesh& m = s.mesh();
  auto set_boundary = [&](double t) {
    for (Side side : {Side::West, Side::East, Side::North, Side::South})
      for (int k = 0; k < m.side_faces(side); ++k) bc[side].u[k] = exact(m.fy[m.boundary_face(side, k)], t);
  };
  set_boundary(0.0);
  std::vector<double> u0(m.cells()), v0(m.cells(), 0.0);
  for (int c = 0; c < m.cells(); ++c) u0[c] = exact(m.yc[c], 0.0);
  s.initialise(u0, v0);
  testing::advance_equal_steps(s, 2 * M_PI / kOmega, steps, set_boundary);
  Result r;
  r.u = s.u();
  double vol = 0;
  for (int c = 0; c < m.cells(); ++c) {
    const double d = (s.u()[c] - exact(m.yc[c], s.time())) / kU;
    r.error += d * d * m.volume[c], vol += m.volume[c];
  }
  r.error = std::sqrt(r.error / vol);
  return r;
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t c = 0; c < a.size(); ++c) s += (a[c] - b[c]) * (a[c] - b[c]);
  return std::sqrt(s / a.size());
}

// Observed order from N, 2N, 4N steps per period (differences of successive
// solutions on the one grid, free of the spatial error).
double observed_order(TimeScheme scheme, int steps) {
  Result a = oscillating_plate(scheme, steps), b = oscillating_plate(scheme, 2 * steps),
         c = oscillating_plate(scheme, 4 * steps);
  const double d1 = rms_difference(a.u, b.u), d2 = rms_difference(b.u, c.u);
  std::printf(
      "Stokes plate, %s, %d/%d/%d steps per period: L2 error against the exact wave %.3e %.3e %.3e; "
      "differences %.3e %.3e, observed order %.2f\n",
      scheme == TimeScheme::Bdf2 ? "BDF2" : "Euler", steps, 2 * steps, 4 * steps, a.error, b.error, c.error, d1, d2,
      std::log2(d1 / d2));
  return std::log2(d1 / d2);
}

TEST(StokesOscillatingPlate, Bdf2SecondOrderInTime) {
  EXPECT_GE(observed_order(TimeScheme::Bdf2, 32), 1.8);
  // The wave itself: 64 steps per period with BDF2 are within 0.2 % of U of the exact profile (8.1e-4).
  EXPECT_LT(oscillating_plate(TimeScheme::Bdf2, 64).error, 2e-3);
}

TEST(StokesOscillatingPlate, EulerFirstOrderInTime) {
  const double order = observed_order(TimeScheme::Euler, 32);
  EXPECT_GT(order, 0.8);
  EXPECT_LT(order, 1.3);
}

}  // namespace
}  // namespace cosim::flow
