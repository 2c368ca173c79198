// PROTOCOL.md §13: a step repeated from a checkpoint is bit for bit the first
// attempt. The fluid's state is the C-grid (with its elliptic solver's history)
// and the flow solver; both are saved and restored, and the repeated step must
// give the same grid, velocity and pressure to the last bit.
#include "cosim/common/config.hpp"
#include "cosim/common/geometry.hpp"
#include "cosim/common/recorder.hpp"
#include "cosim/common/run_settings.hpp"
#include "cosim/common/threads.hpp"
#include "cosim/flow/ale_solver.hpp"
#include "cosim/flow/fluid_adapter.hpp"
#include "cosim/grid/c_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace cosim;

namespace {

// A slowly inflating cap descending at 2 m/s: step n's shape.
Meridian shape(int n, double dt) {
  const double angle = (50.0 + 0.02 * n) * M_PI / 180.0;
  Meridian m = spherical_cap(2.1336, angle, 25, 0.0);
  for (double& y : m.y) y -= 2.0 * n * dt;
  return m;
}

struct Fluid {
  grid::CGrid grid;
  flow::AleFlowSolver solver;
  Fluid(const grid::GridSettings& s, const Meridian& body, const flow::FlowProperties& p)
      : grid(make(s, body)), solver(grid.grid(), grid::Geometry::Axisymmetric, p) {
    auto& bc = solver.boundaries();
    bc[flow::Side::West].kind = bc[flow::Side::East].kind = flow::BoundaryKind::Axis;
    bc[flow::Side::South].kind = flow::BoundaryKind::Wall;
    bc[flow::Side::North].kind = flow::BoundaryKind::FarField;
    const int nc = solver.mesh().cells();
    solver.initialise(std::vector<double>(nc, 0.0), std::vector<double>(nc, 0.0), 0.0);
  }
  static grid::CGrid make(const grid::GridSettings& s, const Meridian& body) {
    grid::CGrid g(s);
    g.generate(body, -5.0);
    return g;
  }
  void step(int n, double dt) {
    grid.update(shape(n, dt), -5.0 - 2.0 * n * dt);
    std::fill(solver.boundaries()[flow::Side::South].v.begin(), solver.boundaries()[flow::Side::South].v.end(), -2.0);
    solver.move_grid(grid.grid());
    solver.advance(dt);
  }
};

}  // namespace

// As the implicit scheme runs: every step saves, attempts, restores and
// repeats; the last repeat stands and the next step starts from it.
static void check_repeats(flow::Predictor predictor, double dt, flow::TimeScheme scheme = flow::TimeScheme::Euler,
                          bool nonorthogonal_pressure = false, bool turbulent = false) {
  grid::GridSettings s;
  s.cells_around = 40, s.cells_out = 30, s.first_cell_m = 0.02, s.far_field_radius_m = 20;
  flow::FlowProperties p;
  p.density = 1.225, p.kinematic_viscosity = 1.5e-5, p.predictor = predictor;
  p.time_scheme = scheme, p.nonorthogonal_pressure = nonorthogonal_pressure;
  if (turbulent) p.turbulence.model = flow::TurbulenceModel::SpalartAllmaras;
  Fluid f(s, shape(0, dt), p);
  for (int n = 1; n <= 4; ++n) {
    const grid::CGrid saved_grid = f.grid;
    const flow::FlowState saved = f.solver.checkpoint();
    f.step(n, dt);
    const std::vector<double> x1 = f.grid.grid().x, u1 = f.solver.u(), p1 = f.solver.p(), nu1 = f.solver.nu_tilde();
    for (int repeat = 0; repeat < 2; ++repeat) {
      f.grid = saved_grid;
      f.solver.restore(saved);
      f.step(n, dt);
      EXPECT_EQ(f.solver.nu_tilde(), nu1) << "nu_tilde, step " << n << ", repeat " << repeat;
      EXPECT_EQ(f.grid.grid().x, x1) << "grid, step " << n << ", repeat " << repeat;
      EXPECT_EQ(f.solver.u(), u1) << "u, step " << n << ", repeat " << repeat;
      EXPECT_EQ(f.solver.p(), p1) << "p, step " << n << ", repeat " << repeat;
    }
  }
}

TEST(FluidCheckpoint, RepeatedStepIsBitIdenticalToTheFirstAttempt) { check_repeats(flow::Predictor::Heun, 2e-4); }
// The implicit predictor's operator is assembled in every step from the
// step's own fluxes: nothing of an earlier attempt survives a restore.
TEST(FluidCheckpoint, ImplicitPredictorRepeatsBitForBit) { check_repeats(flow::Predictor::Implicit, 2e-3); }
// BDF2 reads the level n-1 (velocities, volumes, swept volumes, fluxes, the
// last step): it is in the checkpoint, so a repeat from step 2 on (the first
// BDF2 step, after the Euler start) is bit for bit; with the implicit
// non-orthogonal pressure term as well.
TEST(FluidCheckpoint, Bdf2RepeatsBitForBit) {
  check_repeats(flow::Predictor::Implicit, 2e-3, flow::TimeScheme::Bdf2, true);
}
// The Spalart-Allmaras variable is part of the flow's state; the wall distance
// is of the step's starting grid, which a restore returns to.
TEST(FluidCheckpoint, TurbulentStepRepeatsBitForBit) {
  check_repeats(flow::Predictor::Implicit, 2e-3, flow::TimeScheme::Euler, false, true);
}

// The same through the fluid participant (grid, flow, surface loads), driven as
// the implicit scheme drives it; with a porous canopy the last through-flow
// (the next step's linearisation) is part of the state. On two threads
// (fluid.threads) as on one: the blocked sums do not depend on the timing.
static void check_participant_repeats(bool porous, int threads = 1) {
  nlohmann::json doc = {
      {"run", {{"t_end_s", 0.01}, {"dt_max_s", 2e-4}}},
      {"fluid",
       {{"density_kg_per_m3", 1.225},
        {"kinematic_viscosity_m2_per_s", 1.5e-5},
        {"grid", {{"cells_around", 40}, {"cells_out", 30}, {"first_cell_m", 0.02}, {"far_field_radius_m", 20}}}}}};
  if (porous)
    doc["fluid"]["porosity"] = {{"law", "quadratic"}, {"rated_flow_m_per_s", 0.508}, {"quadratic_fraction", 0.5}};
  if (threads != 1) doc["fluid"]["threads"] = threads;
  const Config config = Config::from_json(doc);
  ParticipantAir air(CaseAir::parse(config));
  auto fluid = flow::make_fluid_adapter(config.section("fluid"), RunSettings::parse(config.section("run")), air);
  const std::string file = ::testing::TempDir() + (porous ? "fluid_checkpoint_porous" : "fluid_checkpoint") +
                           std::to_string(threads) + ".h5";
  Recorder recorder(file, 10);
  const double dt = 2e-4;
  auto state = [&](int n, double speed = -2.0) {
    Meridian m = shape(n, dt);
    InterfaceState s;
    s.x = m.r, s.y = m.y, s.u.assign(m.size(), 0.0), s.v.assign(m.size(), speed);
    s.payload_position = -5.0 - 2.0 * n * dt, s.payload_velocity = speed;
    return s;
  };
  fluid->start(recorder, state(0));
  double t = 0;
  for (int n = 1; n <= 4; ++n) {
    fluid->stable_dt();
    fluid->save_checkpoint();
    fluid->advance(state(n), t, dt);
    const std::vector<double> first = fluid->loads().dp;
    // Another trial state between the repeats (a coupling iterate), then the first again.
    for (double speed : {-2.0, -3.0, -2.0}) {
      fluid->restore_checkpoint();
      fluid->advance(state(n, speed), t, dt);
      if (speed == -2.0) {
        EXPECT_EQ(fluid->loads().dp, first) << "step " << n;
      }
    }
    fluid->record(n, t + dt);
    recorder.end_step();
    t += dt;
  }
}

TEST(FluidCheckpoint, ParticipantRepeatsItsLoadsBitForBit) { check_participant_repeats(false); }
TEST(FluidCheckpoint, PorousParticipantRepeatsItsLoadsBitForBit) { check_participant_repeats(true); }
TEST(FluidCheckpoint, PorousParticipantOnTwoThreadsRepeatsItsLoadsBitForBit) {
  check_participant_repeats(true, 2);
  EXPECT_EQ(compute_threads(), 2);  // the adapter took fluid.threads
  set_compute_threads(1);
}
