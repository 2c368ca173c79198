// Womersley flow (axisymmetric): a circular pipe of radius R driven by an
// oscillating axial pressure gradient -dp/dy = K cos(w t). The periodic state
// is exact (Womersley 1955, J. Physiol. 127: 553-563):
//   v(r, t) = Re{ K / (i w rho) [1 - J0(i^{3/2} a r / R) / J0(i^{3/2} a)] e^{i w t} },
//   a = R sqrt(w / nu) (the Womersley number),  u = 0,
// the unsteady viscous term in cylindrical coordinates with its 1/r part and
// the axis, where the Stokes plate (test_stokes_plate.cpp) has the planar one.
// The gradient is the body force K cos(w t) / rho along the axis (the same
// momentum equation with p' = p + K y cos(w t)), so the exact pressure is
// uniform.
//
// Pipe 0 <= y <= 8 R of 16 axial x 256 radial cells; the axis and the no-slip
// wall are sides, the two ends carry the exact profile. The ends fix the flow
// rate through every cross-section (the discrete continuity), not the shape of
// the profile: that is free away from them, and the error is measured over the
// middle R of the pipe (the same to 4 digits with 32 cells or a pipe 16 R long).
// A short pipe would not do: 0.1 R long (64 radial cells), the projection holds every cell near
// the end profile, and Euler's error at 16 steps a period is 2.8e-4 instead of
// 1.4e-2. From the exact state at t = 0, one period in N equal steps.
#include "cosim/flow/ale_solver.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

namespace cosim::flow {
namespace {

using Complex = std::complex<double>;

// J0(z) = sum_k (-z^2 / 4)^k / (k!)^2 (A&S 9.1.10), summed until the terms
// fall below 1e-17 of the sum: for |z| <= 10 the largest term is below 3e3 and
// the round-off stays near 1e-13 of it.
Complex bessel_j0(Complex z) {
  const Complex q = -0.25 * z * z;
  Complex term = 1.0, sum = 1.0;
  for (int k = 1; k < 200; ++k) {
    term *= q / double(k * k);
    sum += term;
    if (std::abs(term) < 1e-17 * std::abs(sum)) break;
  }
  return sum;
}

// The Kelvin functions ber + i bei (x) = J0(x e^{3 i pi / 4}) (A&S 9.9.1) from
// A&S Table 9.12.
TEST(WomersleyPipe, BesselJ0OfComplexArgumentMatchesKelvinTables) {
  const Complex i32 = std::polar(1.0, 0.75 * M_PI);
  const Complex j1 = bessel_j0(1.0 * i32), j4 = bessel_j0(4.0 * i32);
  EXPECT_NEAR(j1.real(), 0.98438178, 1e-8);
  EXPECT_NEAR(j1.imag(), 0.24956604, 1e-8);
  EXPECT_NEAR(j4.real(), -2.563416557, 1e-9);
  EXPECT_NEAR(j4.imag(), 2.292690323, 1e-9);
  // A real argument: J0(2.404825557695773) = 0 (its first zero, A&S Table 9.5).
  EXPECT_NEAR(std::abs(bessel_j0(2.404825557695773)), 0.0, 1e-14);
}

constexpr double kRadius = 1.0, kOmega = 2 * M_PI, kRho = 1.0, kGradient = 1.0;  // K [Pa/m]
constexpr double kAlpha = 4.0;
constexpr double kNu = kOmega * kRadius * kRadius / (kAlpha * kAlpha);
constexpr double kScale = kGradient / (kOmega * kRho);  // the velocity scale K / (w rho)

double exact(double r, double t) {
  const Complex i32 = std::polar(1.0, 0.75 * M_PI), i(0.0, 1.0);
  const Complex shape = 1.0 - bessel_j0(i32 * kAlpha * r / kRadius) / bessel_j0(i32 * kAlpha);
  return (kGradient / (i * kOmega * kRho) * shape * std::exp(i * kOmega * t)).real();
}

// L2 of v - exact over the middle R of the pipe, relative to K / (w rho), after one period.
double womersley(TimeScheme scheme, int steps) {
  constexpr int axial_cells = 16, radial_cells = 256;
  constexpr double L = 8.0 * kRadius;
  FlowProperties props;
  props.density = kRho, props.kinematic_viscosity = kNu;
  props.predictor = Predictor::Implicit;
  props.time_scheme = scheme;
  props.implicit_tolerance = 1e-13;
  props.pressure.tolerance = 1e-12;
  // i along the axis (downward, so that the cells are right-handed), j along the radius: the implicit
  // predictor's line solves (implicit_momentum.hpp, lines along j) take the stiff radial diffusion whole.
  auto pipe = [&](double s, double t, double& x, double& y) { x = kRadius * t, y = L * (1 - s); };
  AleFlowSolver s(testing::rectangle(axial_cells, radial_cells, 0.0, 1.0, 0.0, 1.0, pipe), Geometry::Axisymmetric,
                  props);
  Boundaries& bc = s.boundaries();
  bc[Side::South].kind = BoundaryKind::Axis;
  bc[Side::North].kind = BoundaryKind::Wall;
  bc[Side::West].kind = bc[Side::East].kind = BoundaryKind::FarField;
  const FvMesh& m = s.mesh();
  auto set_ends = [&](double t) {
    for (Side side : {Side::West, Side::East})
      for (int k = 0; k < m.side_faces(side); ++k) bc[side].v[k] = exact(m.fx[m.boundary_face(side, k)], t);
  };
  s.set_source([](double, double, double t, double& fr, double& fy) {
    fr = 0.0;
    fy = kGradient / kRho * std::cos(kOmega * t);
  });
  set_ends(0.0);
  std::vector<double> u0(m.cells(), 0.0), v0(m.cells());
  for (int c = 0; c < m.cells(); ++c) v0[c] = exact(m.xc[c], 0.0);
  s.initialise(u0, v0);
  testing::advance_equal_steps(s, 2 * M_PI / kOmega, steps, set_ends);
  double error = 0, vol = 0;
  for (int c = 0; c < m.cells(); ++c) {
    if (std::abs(m.yc[c] - 0.5 * L) > 0.5 * kRadius) continue;
    const double d = (s.v()[c] - exact(m.xc[c], s.time())) / kScale;
    error += d * d * m.volume[c], vol += m.volume[c];
  }
  return std::sqrt(error / vol);
}

// Observed order from the error against the exact profile at N, 2N, 4N steps
// per period, from the last two (the grid's own error, 1.3e-5, is 4 % of the
// finest step's with BDF2).
struct Orders {
  double order = 0, finest_error = 0;
};

Orders observed_order(TimeScheme scheme, int steps) {
  const double e1 = womersley(scheme, steps), e2 = womersley(scheme, 2 * steps), e4 = womersley(scheme, 4 * steps);
  std::printf("Womersley pipe (alpha %.0f), %s, %d/%d/%d steps per period: L2 error against the exact profile "
              "%.3e %.3e %.3e, observed orders %.2f %.2f\n",
              kAlpha, scheme == TimeScheme::Bdf2 ? "BDF2" : "Euler", steps, 2 * steps, 4 * steps, e1, e2, e4,
              std::log2(e1 / e2), std::log2(e2 / e4));
  return {std::log2(e2 / e4), e4};
}

TEST(WomersleyPipe, Bdf2SecondOrderInTime) {
  const Orders o = observed_order(TimeScheme::Bdf2, 16);
  EXPECT_GE(o.order, 1.8);
  // The profile itself: 64 steps a period are within 5e-4 of K / (w rho) (the grid's own error,
  // at 2048 steps, is 1.3e-5).
  EXPECT_LT(o.finest_error, 5e-4);
}

TEST(WomersleyPipe, EulerFirstOrderInTime) {
  const double order = observed_order(TimeScheme::Euler, 16).order;
  EXPECT_GT(order, 0.8);
  EXPECT_LT(order, 1.3);
}

}  // namespace
}  // namespace cosim::flow
