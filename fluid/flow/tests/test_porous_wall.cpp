// The porous baffle (porous_wall.hpp) against exact solutions.
//
// A porous plate across a channel (planar) or a pipe (axisymmetric) that sits
// on the seam of a periodic domain: the two end sides (i = 0 and i = ni) are
// Wall faces paired across the plate, the sides along the flow slip walls
// (the pipe: the axis and a slip wall), and a uniform body force f drives the
// flow. At steady state the flow is a uniform plug w, the pressure is linear,
// rho f L above the entry at the exit face, and that is the pressure jump
// across the plate: a w + b w |w| = rho f L exactly, with the wall-face
// (extrapolated) pressures of both faces. Also: mass is conserved cell by
// cell, the repeated step is bit for bit, and a baffle without porosity is
// the solid wall.
#include "cosim/flow/ale_solver.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace cosim::flow {
namespace {

struct Plate {
  bool axisymmetric = false;
  PorousLaw law;
  PressureMethod method = PressureMethod::ConjugateGradientMultigrid;
  Predictor predictor = Predictor::Heun;
  int ni = 16, nj = 6;
  bool links_in_preconditioner = true;
};

constexpr double kRho = 1.2, kForce = 10.0, kLength = 1.0, kWidth = 0.4;

// The channel: x along the flow (i), y across (j). The pipe: y along the flow,
// decreasing with i, r = x across (j), the axis at j = 0 (counter-clockwise cells).
AleFlowSolver make_plate(const Plate& c) {
  FlowProperties props;
  props.density = kRho, props.kinematic_viscosity = 0.01;
  props.pressure.method = c.method, props.pressure.tolerance = 1e-13;
  props.predictor = c.predictor;
  props.pressure.links_in_preconditioner = c.links_in_preconditioner;
  StructuredGrid g =
      c.axisymmetric
          ? testing::rectangle(c.ni, c.nj, 0, 1, 0, 1,
                               [](double s, double t, double& x, double& y) { x = kWidth * t, y = kLength * (1 - s); })
          : testing::rectangle(c.ni, c.nj, 0.0, kLength, 0.0, kWidth);
  AleFlowSolver s(g, c.axisymmetric ? Geometry::Axisymmetric : Geometry::Planar, props);
  Boundaries& bc = s.boundaries();
  bc[Side::West].kind = bc[Side::East].kind = BoundaryKind::Wall;
  bc[Side::South].kind = c.axisymmetric ? BoundaryKind::Axis : BoundaryKind::Symmetry;
  bc[Side::North].kind = BoundaryKind::Symmetry;
  const FvMesh& m = s.mesh();
  std::vector<PorousFacePair> pairs;  // the flow leaves through the East face and comes back through the West
  pairs.reserve(c.nj);
  for (int k = 0; k < c.nj; ++k) pairs.push_back({m.boundary_face(Side::East, k), m.boundary_face(Side::West, k)});
  s.set_porous_baffle(PorousBaffle(c.law, pairs));
  const bool axi = c.axisymmetric;
  s.set_source([axi](double, double, double, double& fx, double& fy) {
    fx = axi ? 0.0 : kForce;
    fy = axi ? -kForce : 0.0;
  });
  s.initialise(std::vector<double>(m.cells(), 0.0), std::vector<double>(m.cells(), 0.0));
  return s;
}

struct Result {
  double w_error = 0, law_error = 0, divergence = 0;
  int steps = 0;
};

Result run_to_steady(const Plate& c) {
  AleFlowSolver s = make_plate(c);
  const FvMesh& m = s.mesh();
  const double w_exact = c.law.velocity(kRho * kForce * kLength);
  Result r;
  double last = 0;
  for (r.steps = 1; r.steps <= 4000; ++r.steps) {
    StepReport rep = s.advance(s.stable_dt(c.predictor == Predictor::Heun ? 0.5 : 5.0, 0.2));
    r.divergence = rep.max_divergence;
    const double w = s.porous_state().velocity[0];
    if (r.steps > 10 && std::abs(w - last) < 1e-15 * w_exact) break;
    last = w;
  }
  const std::vector<double> p_from = s.boundary_pressure(Side::East), p_to = s.boundary_pressure(Side::West);
  const double dp_exact = kRho * kForce * kLength;
  for (int k = 0; k < c.nj; ++k) {
    const double w = s.porous_state().velocity[k];
    r.w_error = std::max(r.w_error, std::abs(w - w_exact) / w_exact);
    r.law_error = std::max(r.law_error, std::abs(c.law.pressure_difference(w) - (p_from[k] - p_to[k])) / dp_exact);
  }
  // Mass balance relative to the through-flow rate per cell volume.
  double rate = w_exact * m.area[s.porous_baffle().pairs()[0].from] / m.volume[m.cell(c.ni - 1, 0)];
  r.divergence /= rate;
  return r;
}

void check_plate(const char* name, Plate c) {
  for (bool quadratic : {false, true}) {
    // Linear: dp = 12 w; quadratic: 6 w + 6 w |w|; both w = 1 m/s at rho f L = 12 Pa.
    c.law = quadratic ? PorousLaw{6.0, 6.0} : PorousLaw{12.0, 0.0};
    Result r = run_to_steady(c);
    std::printf("%s, %s law: %d steps, w error %.2e, law error (wall-face dp) %.2e, max |div| / (Q/V) %.2e\n", name,
                quadratic ? "quadratic" : "linear", r.steps, r.w_error, r.law_error, r.divergence);
    EXPECT_LT(r.w_error, 1e-8) << name;
    EXPECT_LT(r.law_error, 1e-8) << name;
    EXPECT_LT(r.divergence, 1e-10) << name;
  }
}

TEST(PorousWall, PlateAcrossAChannelFollowsTheLaw) { check_plate("channel", {}); }
TEST(PorousWall, PlateAcrossAPipeFollowsTheLaw) {
  Plate c;
  c.axisymmetric = true;
  check_plate("pipe", c);
}
TEST(PorousWall, PlateWithIncompleteCholeskyAndImplicitPredictor) {
  Plate c;
  c.method = PressureMethod::ConjugateGradientIC, c.predictor = Predictor::Implicit;
  check_plate("channel, incomplete Cholesky, implicit CFL 5", c);
  c.axisymmetric = true;
  check_plate("pipe, incomplete Cholesky, implicit CFL 5", c);
}

// Enough cells for a multigrid hierarchy: the links on the coarse levels, or
// the V-cycle of the 5-point part alone as the preconditioner.
TEST(PorousWall, PlateOnAMultigridHierarchy) {
  for (bool links : {true, false}) {
    Plate c;
    c.ni = 48, c.nj = 24, c.law = PorousLaw{6.0, 6.0}, c.links_in_preconditioner = links;
    Result r = run_to_steady(c);
    std::printf("48 x 24 channel, links %s: %d steps, w error %.2e, law error %.2e\n",
                links ? "on every level" : "in the CG operator only", r.steps, r.w_error, r.law_error);
    EXPECT_LT(r.w_error, 1e-8);
    EXPECT_LT(r.law_error, 1e-8);
  }
}

TEST(PorousWall, LawFromTheRating) {
  // MIL-C-7020 Type I at its rated 0.508 m/s and 124.54 Pa (100 ft^3/ft^2/min at 0.5 in. of water).
  PorousLaw lin = porous_law_from_rating(0.508, 124.54, 0.0), quad = porous_law_from_rating(0.508, 124.54, 0.5);
  EXPECT_NEAR(lin.pressure_difference(0.508), 124.54, 1e-12);
  EXPECT_NEAR(quad.pressure_difference(0.508), 124.54, 1e-12);
  EXPECT_NEAR(quad.quadratic * 0.508 * 0.508, 0.5 * 124.54, 1e-12);
  EXPECT_NEAR(quad.velocity(quad.pressure_difference(-0.3)), -0.3, 1e-15);
  EXPECT_FALSE(porous_law_from_rating(0.0, 124.54, 0.0).porous());
}

// w_prev is the next step's linearisation: it travels in the checkpoint.
TEST(PorousWall, RepeatedStepIsBitForBit) {
  Plate c;
  c.law = PorousLaw{6.0, 6.0};
  AleFlowSolver s = make_plate(c);
  for (int n = 0; n < 5; ++n) s.advance(0.02);
  const FlowState saved = s.checkpoint();
  s.advance(0.02), s.advance(0.02);
  const std::vector<double> u1 = s.u(), p1 = s.p(), w1 = s.porous_state().velocity;
  for (int repeat = 0; repeat < 2; ++repeat) {
    s.restore(saved);
    s.advance(0.02), s.advance(0.02);
    EXPECT_EQ(s.u(), u1);
    EXPECT_EQ(s.p(), p1);
    EXPECT_EQ(s.porous_state().velocity, w1);
  }
}

// A baffle without porosity (rated flow 0) is the solid wall, bit for bit.
TEST(PorousWall, NoPorosityIsTheSolidWall) {
  auto run = [](bool with_baffle) {
    FlowProperties props;
    props.density = kRho, props.kinematic_viscosity = 0.01;
    props.pressure.method = PressureMethod::ConjugateGradientMultigrid;
    AleFlowSolver s(testing::rectangle(20, 14, 0.0, 1.0, 0.0, 1.0,
                                       [](double sx, double t, double& x, double& y) {
                                         x += 0.05 * std::sin(M_PI * sx) * std::sin(2 * M_PI * t);
                                         y += 0.04 * std::sin(2 * M_PI * sx) * std::sin(M_PI * t);
                                       }),
                    Geometry::Axisymmetric, props);
    Boundaries& bc = s.boundaries();
    bc[Side::West].kind = BoundaryKind::Axis;
    bc[Side::South].kind = bc[Side::East].kind = BoundaryKind::Wall;
    bc[Side::North].kind = BoundaryKind::FarField;
    const FvMesh& m = s.mesh();
    if (with_baffle)
      s.set_porous_baffle(PorousBaffle(porous_law_from_rating(0.0, 124.54, 0.0),
                                       {{m.boundary_face(Side::South, 3), m.boundary_face(Side::East, 5)}}));
    for (int k = 0; k < m.ni; ++k) bc[Side::North].v[k] = -1.0;
    s.initialise(std::vector<double>(m.cells(), 0.0), std::vector<double>(m.cells(), -1.0));
    for (int n = 0; n < 10; ++n) s.advance(s.stable_dt(0.5));
    return std::make_pair(s.u(), s.p());
  };
  EXPECT_EQ(run(true), run(false));
}

}  // namespace
}  // namespace cosim::flow
