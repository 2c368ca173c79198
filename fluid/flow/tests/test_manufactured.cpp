// Manufactured solution on a curved, moving axisymmetric grid (docs/validation.md §3): observed spatial order >= 1.8.
//
// Exact, steady, divergence-free from the Stokes stream function psi = r^2 phi,
// phi = cos(pi r / 2) sin(pi y):
//   u = -(1/r) psi_y = -r phi_y,   v = (1/r) psi_r = 2 phi + r phi_r,
//   p = rho cos(pi r) cos(pi y) / 2,
// regular on the axis (u ~ r, dv/dr = 0). The body force that makes it a
// solution is f = (u.grad)u + grad(p)/rho - nu (lap u - e_r u/r^2), evaluated by
// fourth-order finite differences of the exact fields. The grid moves
// periodically inside the fixed unit square, so the ALE fluxes (u - w) and the
// swept volumes take part; dt ~ h^2 (diffusive limit) keeps the time error
// below the spatial one.
//
// Unsteady variant (the observed order in time): the same fields times
// g(t) = 1 + A sin(W t), u = g u_s, p = g p_s (still divergence-free), with
// f = g' u_s + g^2 (u_s.grad)u_s + g grad(p_s)/rho - g nu (lap u_s - e_r u_s,r/r^2),
// from the exact initial velocity and pressure on one grid with fixed steps
// dt, dt/2, dt/4: the differences of successive solutions fall as dt^p.
#include "cosim/flow/ale_solver.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

namespace cosim::flow {
namespace {

constexpr double kNu = 0.1, kRho = 1.0;

double ex_u(double r, double y) { return -r * M_PI * std::cos(M_PI * r / 2) * std::cos(M_PI * y); }
double ex_v(double r, double y) {
  return 2 * std::cos(M_PI * r / 2) * std::sin(M_PI * y) - r * (M_PI / 2) * std::sin(M_PI * r / 2) * std::sin(M_PI * y);
}
double ex_p(double r, double y) { return kRho * 0.5 * std::cos(M_PI * r) * std::cos(M_PI * y); }

// Fourth-order central differences.
template <class F>
double d1(F f, double r, double y, int dir) {
  const double h = 1e-3;
  auto at = [&](double k) { return dir == 0 ? f(r + k * h, y) : f(r, y + k * h); };
  return (-at(2) + 8 * at(1) - 8 * at(-1) + at(-2)) / (12 * h);
}
template <class F>
double d2(F f, double r, double y, int dir) {
  const double h = 1e-3;
  auto at = [&](double k) { return dir == 0 ? f(r + k * h, y) : f(r, y + k * h); };
  return (-at(2) + 16 * at(1) - 30 * at(0) + 16 * at(-1) - at(-2)) / (12 * h * h);
}

// The steady parts of f: convection, pressure gradient, viscous term.
void force_parts(double r, double y, double conv[2], double pres[2], double visc[2]) {
  double u = ex_u(r, y), v = ex_v(r, y);
  double lap_u = d2(ex_u, r, y, 0) + d1(ex_u, r, y, 0) / r + d2(ex_u, r, y, 1) - u / (r * r);
  double lap_v = d2(ex_v, r, y, 0) + d1(ex_v, r, y, 0) / r + d2(ex_v, r, y, 1);
  conv[0] = u * d1(ex_u, r, y, 0) + v * d1(ex_u, r, y, 1), conv[1] = u * d1(ex_v, r, y, 0) + v * d1(ex_v, r, y, 1);
  pres[0] = d1(ex_p, r, y, 0) / kRho, pres[1] = d1(ex_p, r, y, 1) / kRho;
  visc[0] = -kNu * lap_u, visc[1] = -kNu * lap_v;
}

void body_force(double r, double y, double, double& fr, double& fy) {
  double conv[2], pres[2], visc[2];
  force_parts(r, y, conv, pres, visc);
  fr = conv[0] + pres[0] + visc[0], fy = conv[1] + pres[1] + visc[1];
}

// The unsteady variant's amplitude g(t) and its rate.
constexpr double kAmplitude = 0.5, kFrequency = 5.0;
double g_of(double t) { return 1 + kAmplitude * std::sin(kFrequency * t); }
double g_rate(double t) { return kAmplitude * kFrequency * std::cos(kFrequency * t); }

void unsteady_body_force(double r, double y, double t, double& fr, double& fy) {
  double conv[2], pres[2], visc[2];
  force_parts(r, y, conv, pres, visc);
  const double g = g_of(t), gt = g_rate(t);
  fr = gt * ex_u(r, y) + g * g * conv[0] + g * (pres[0] + visc[0]);
  fy = gt * ex_v(r, y) + g * g * conv[1] + g * (pres[1] + visc[1]);
}

// Curved at rest, and breathing in time; boundary vertices stay on the square.
StructuredGrid curved_grid(int n, double t) {
  return testing::rectangle(n, n, 0.0, 1.0, 0.0, 1.0, [t](double s, double q, double& x, double& y) {
    double a = 0.08 * (1 + 0.5 * std::sin(4 * t)), b = 0.06 * std::cos(3 * t);
    x = s + a * std::sin(M_PI * s) * std::sin(M_PI * q);
    y = q + b * std::sin(M_PI * s) * std::sin(2 * M_PI * q) + 0.05 * std::sin(M_PI * q) * std::sin(2 * M_PI * s);
  });
}

struct Errors {
  double u = 0, p = 0;
  std::vector<double> uc, vc, pc, volume;  // the solution at the end (cell values)
};

struct RunOptions {
  Predictor predictor = Predictor::Heun;
  double cfl = 0.4;
  TimeScheme scheme = TimeScheme::Euler;
  bool unsteady = false;       // g(t) and the exact initial pressure
  int steps = 0;               // > 0: this many equal steps to t_end instead of the CFL number
  bool moving = true;          // the breathing grid, or the curved grid at rest
  double t_end = 0.4;          // started from the exact field, so any time will do
  bool nonorthogonal = false;  // the pressure gradient's non-orthogonal part implicit
};

Errors run(int n, RunOptions o = {}) {
  FlowProperties props;
  props.density = kRho, props.kinematic_viscosity = kNu;
  props.pressure.method = PressureMethod::ConjugateGradientMultigrid;
  props.pressure.tolerance = 1e-11;
  props.predictor = o.predictor;
  props.time_scheme = o.scheme;
  props.nonorthogonal_pressure = o.nonorthogonal;
  props.implicit_tolerance = 1e-12;
  AleFlowSolver s(curved_grid(n, 0.0), Geometry::Axisymmetric, props);
  s.set_source(o.unsteady ? unsteady_body_force : body_force);
  auto g = [&](double t) { return o.unsteady ? g_of(t) : 1.0; };
  Boundaries& bc = s.boundaries();
  bc[Side::West].kind = BoundaryKind::Axis;
  for (Side side : {Side::East, Side::South, Side::North}) bc[side].kind = BoundaryKind::FarField;
  double t = 0.0;  // the time of the boundary values
  auto set_boundary = [&]() {
    const FvMesh& m = s.mesh();
    for (Side side : {Side::East, Side::South, Side::North})
      for (int k = 0; k < m.side_faces(side); ++k) {
        int f = m.boundary_face(side, k);
        bc[side].u[k] = g(t) * ex_u(m.fx[f], m.fy[f]), bc[side].v[k] = g(t) * ex_v(m.fx[f], m.fy[f]);
      }
  };
  set_boundary();
  const FvMesh& m = s.mesh();
  std::vector<double> u0(m.cells()), v0(m.cells());
  for (int c = 0; c < m.cells(); ++c) u0[c] = ex_u(m.xc[c], m.yc[c]), v0[c] = ex_v(m.xc[c], m.yc[c]);
  s.initialise(u0, v0);
  if (o.unsteady) {
    std::vector<double> p0(m.cells());
    for (int c = 0; c < m.cells(); ++c) p0[c] = ex_p(m.xc[c], m.yc[c]);
    s.set_pressure(p0);
  }
  const double t_end = o.t_end;
  while (s.time() < t_end - 1e-12) {
    double dt = o.steps > 0 ? t_end / o.steps : std::min(s.stable_dt(o.cfl), t_end - s.time());
    if (o.unsteady) t = s.time() + dt, set_boundary();  // the values at the end of the step
    if (o.moving) s.move_grid(curved_grid(n, s.time() + dt));
    s.advance(dt);
    if (!o.unsteady) set_boundary();  // boundary faces stay put; kept general
  }
  Errors e;
  const double ge = g(s.time());
  double vol = 0, pmean = 0;
  for (int c = 0; c < m.cells(); ++c)
    pmean += (s.p()[c] - ge * ex_p(m.xc[c], m.yc[c])) * m.volume[c], vol += m.volume[c];
  pmean /= vol;
  for (int c = 0; c < m.cells(); ++c) {
    double du = s.u()[c] - ge * ex_u(m.xc[c], m.yc[c]), dv = s.v()[c] - ge * ex_v(m.xc[c], m.yc[c]);
    double dp = s.p()[c] - ge * ex_p(m.xc[c], m.yc[c]) - pmean;
    e.u += (du * du + dv * dv) * m.volume[c], e.p += dp * dp * m.volume[c];
  }
  e.u = std::sqrt(e.u / vol), e.p = std::sqrt(e.p / vol);
  e.uc = s.u(), e.vc = s.v(), e.pc = s.p(), e.volume = m.volume;
  return e;
}

// Volume-weighted L2 norms of the velocity and the (mean-free) pressure differences of two runs on one grid.
Errors difference(const Errors& a, const Errors& b) {
  Errors d;
  double vol = 0, pmean = 0;
  for (std::size_t c = 0; c < a.volume.size(); ++c) pmean += (a.pc[c] - b.pc[c]) * a.volume[c], vol += a.volume[c];
  pmean /= vol;
  for (std::size_t c = 0; c < a.volume.size(); ++c) {
    double du = a.uc[c] - b.uc[c], dv = a.vc[c] - b.vc[c], dp = a.pc[c] - b.pc[c] - pmean;
    d.u += (du * du + dv * dv) * a.volume[c], d.p += dp * dp * a.volume[c];
  }
  d.u = std::sqrt(d.u / vol), d.p = std::sqrt(d.p / vol);
  return d;
}

TEST(ManufacturedSolution, CurvedMovingAxisymmetricGridSecondOrder) {
  Errors a = run(12), b = run(24), c = run(48);
  double ou = std::log2(b.u / c.u), op = std::log2(b.p / c.p);
  std::printf("MMS velocity L2 %.3e %.3e %.3e (orders %.2f %.2f); pressure L2 %.3e %.3e %.3e (orders %.2f %.2f)\n", a.u,
              b.u, c.u, std::log2(a.u / b.u), ou, a.p, b.p, c.p, std::log2(a.p / b.p), op);
  EXPECT_GE(ou, 1.8);
  EXPECT_GE(op, 1.5);
}

// The same at CFL 2 with the implicit predictor: the time error of its larger
// first-order steps must stay below the second-order spatial error.
TEST(ManufacturedSolution, CurvedMovingAxisymmetricGridImplicitPredictorCfl2) {
  const RunOptions o{Predictor::Implicit, 2.0};
  Errors a = run(12, o), b = run(24, o), c = run(48, o);
  double ou = std::log2(b.u / c.u), op = std::log2(b.p / c.p);
  std::printf(
      "MMS implicit CFL 2: velocity L2 %.3e %.3e %.3e (orders %.2f %.2f); pressure L2 %.3e %.3e %.3e (orders %.2f "
      "%.2f)\n",
      a.u, b.u, c.u, std::log2(a.u / b.u), ou, a.p, b.p, c.p, std::log2(a.p / b.p), op);
  EXPECT_GE(ou, 1.8);
  EXPECT_GE(op, 1.5);
}

// A steady state and the step: the steady manufactured solution on the
// curved grid at rest, run to t = 4 s (40 diffusion times of the cell), with
// BDF2 at CFL 1 and CFL 8. The predictor's part does not depend on the step
// (at a steady state the BDF2 and deferred-correction terms vanish); the face
// fluxes do, through the Rhie–Chow term (dt / a0 rho) (grad(p)_f . S - the face
// gradient of p): O(dt) on a skewed grid when the face gradient is the compact
// normal difference only, O(dt h^2) with the non-orthogonal part implicit.
TEST(ManufacturedSolution, Bdf2SteadyStateDependsOnTheStepOnlyThroughRhieChow) {
  // The steady runs at CFL 1 and 8, with or without the non-orthogonal term.
  auto at_cfl_1_and_8 = [](bool nonorthogonal) {
    RunOptions o{Predictor::Implicit, 1.0, TimeScheme::Bdf2};
    o.moving = false, o.t_end = 4.0, o.nonorthogonal = nonorthogonal;
    Errors at_1 = run(16, o);
    o.cfl = 8.0;
    return std::pair{at_1, run(16, o)};
  };
  const auto [lagged_a, lagged_b] = at_cfl_1_and_8(false);
  Errors lagged = difference(lagged_a, lagged_b);
  std::printf(
      "MMS steady, BDF2 without the non-orthogonal pressure term, CFL 1 and 8: velocity difference %.3e, "
      "pressure %.3e\n",
      lagged.u, lagged.p);
  const auto [a, b] = at_cfl_1_and_8(true);
  Errors d = difference(a, b);
  std::printf(
      "MMS steady, BDF2 at CFL 1 and 8: velocity L2 errors %.4e %.4e, difference %.3e; pressure %.4e %.4e, "
      "difference %.3e\n",
      a.u, b.u, d.u, a.p, b.p, d.p);
  EXPECT_LT(d.u, 0.15 * a.u);    // against the velocity's discretisation error
  EXPECT_LT(3 * d.u, lagged.u);  // the non-orthogonal term removes the O(dt) part
}

// The observed order in time on the breathing grid (16 x 16 cells, the
// unsteady variant, equal steps 0.4 s / N): differences of the solutions at
// N, 2N and 4N steps. BDF2 is second order in the velocity; Euler first.
struct TimeOrder {
  double velocity = 0, pressure = 0;
};
TimeOrder time_order(TimeScheme scheme, int steps, bool nonorthogonal) {
  RunOptions o{Predictor::Implicit, 0.0, scheme, true, steps};
  o.nonorthogonal = nonorthogonal;
  Errors a = run(16, o);
  o.steps = 2 * steps;
  Errors b = run(16, o);
  o.steps = 4 * steps;
  Errors c = run(16, o);
  Errors d1 = difference(a, b), d2 = difference(b, c);
  std::printf(
      "MMS in time, %s%s, N = %d, %d, %d: velocity differences %.3e %.3e (order %.2f), pressure %.3e %.3e "
      "(order %.2f); error against the exact field at 4N: velocity %.3e, pressure %.3e\n",
      scheme == TimeScheme::Bdf2 ? "BDF2" : "Euler", nonorthogonal ? " (implicit non-orthogonal pressure)" : "", steps,
      2 * steps, 4 * steps, d1.u, d2.u, std::log2(d1.u / d2.u), d1.p, d2.p, std::log2(d1.p / d2.p), c.u, c.p);
  return {std::log2(d1.u / d2.u), std::log2(d1.p / d2.p)};
}

TEST(ManufacturedSolution, Bdf2SecondOrderInTimeOnTheMovingGrid) {
  TimeOrder bdf2 = time_order(TimeScheme::Bdf2, 8, true);
  EXPECT_GE(bdf2.velocity, 1.8);
  EXPECT_GE(bdf2.pressure, 1.5);
  TimeOrder lagged = time_order(TimeScheme::Bdf2, 8, false);
  (void)lagged;
  TimeOrder euler = time_order(TimeScheme::Euler, 8, true);
  EXPECT_LT(euler.velocity, 1.3);  // the test tells the two apart
}

}  // namespace
}  // namespace cosim::flow
