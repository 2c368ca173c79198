// The porous baffle on the thin-shell C-grid (porous_wall.hpp): a porous flat
// disk broadside in a uniform stream. The lower surface's face ni-1-k and the
// upper surface's face k exchange one flux per pair; mass balances cell by
// cell, the skirt closure stays solid, the canopy's total through-flow is
// the sum of the pairs and what crosses each surface, and at steady state the
// law holds between the wall-face pressures at every pair. Also: the pressure
// solver's iterations with the baffle's links on the multigrid levels or in
// the CG operator only, on the C-9 case's grid.
#include "cosim/common/geometry.hpp"
#include "cosim/flow/ale_solver.hpp"
#include "cosim/flow/gradients.hpp"
#include "cosim/flow/projection.hpp"
#include "cosim/grid/c_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace cosim;
using namespace cosim::flow;

namespace {

struct Disk {
  grid::CGrid grid;
  AleFlowSolver solver;
  Disk(const grid::GridSettings& gs, const Meridian& body, const FlowProperties& p, const PorousLaw& law, double U)
      : grid(make(gs, body)), solver(grid.grid(), Geometry::Axisymmetric, p) {
    Boundaries& bc = solver.boundaries();
    bc[Side::West].kind = bc[Side::East].kind = BoundaryKind::Axis;
    bc[Side::South].kind = BoundaryKind::Wall;
    bc[Side::North].kind = BoundaryKind::FarField;
    std::fill(bc[Side::North].v.begin(), bc[Side::North].v.end(), U);  // the stream along +y, onto the lower surface
    solver.set_porous_baffle(PorousBaffle(law, thin_shell_pairs(solver.mesh(), grid.layout().surface_cells)));
    const int nc = solver.mesh().cells();
    solver.initialise(std::vector<double>(nc, 0.0), std::vector<double>(nc, U));
  }
  static grid::CGrid make(const grid::GridSettings& s, const Meridian& body) {
    grid::CGrid g(s);
    g.generate(body, -5.0);
    return g;
  }
};

grid::GridSettings small_grid() {
  grid::GridSettings s;
  s.cells_around = 48, s.cells_out = 32, s.first_cell_m = 0.02, s.far_field_radius_m = 12, s.skirt_cells = 8;
  return s;
}

TEST(PorousCGrid, DiskConservesMassAndFollowsTheLawAtEveryPair) {
  FlowProperties p;
  p.density = 1.0, p.kinematic_viscosity = 0.05;  // Re = U D / nu = 40
  p.predictor = Predictor::Implicit, p.pressure.tolerance = 1e-12;
  // The direct-like solver: the per-cell balance asserted below is then round-off, not the
  // multigrid's stopping point (CG-MG at the same tolerance leaves 1.8e-6 1/s).
  p.pressure.method = PressureMethod::ConjugateGradientIC;
  for (bool quadratic : {false, true}) {
    // dp = 1 Pa at w = 0.5 m/s: about a third of the stream passes (k = dp / (rho w^2 / 2) = 8).
    const PorousLaw law = porous_law_from_rating(0.5, 1.0, quadratic ? 0.5 : 0.0);
    Disk d(small_grid(), spherical_cap(1.0, 0.0, 21, 0.0), p, law, 1.0);
    AleFlowSolver& s = d.solver;
    const FvMesh& m = s.mesh();
    const int ni = m.ni, ms = d.grid.layout().surface_cells;
    double law_error = 0, dp_max = 0, worst = 0;
    StepReport rep;
    // The solver's lagged cell gradient of p, followed as it computes it: at the start of a step from p^n
    // (boundary faces extrapolated with the last gradient), at its end from p^{n+1}.
    std::vector<double> gx(m.cells(), 0.0), gy(m.cells(), 0.0), faces;
    auto gradient = [&](const std::vector<double>& pressure) {
      pressure_boundary_values(m, pressure, gx, gy, faces);
      gauss_gradient(m, pressure, faces, gx, gy);
    };
    for (int n = 0; n < 40; ++n) {
      // The step's law: R(w_prev) w = dp, dp between the wall-face pressures of p^{n+1} extrapolated with
      // the gradient of p^n (lagged).
      const std::vector<double> w_prev = s.porous_state().velocity;
      gradient(s.p());
      const std::vector<double> gx_n = gx, gy_n = gy;
      rep = s.advance(s.stable_dt(10.0));
      gradient(s.p());
      auto lagged = [&](int i) {
        const int f = m.boundary_face(Side::South, i), c = m.inner_cell(f);
        return s.p()[c] + gx_n[c] * (m.fx[f] - m.xc[c]) + gy_n[c] * (m.fy[f] - m.yc[c]);
      };
      for (int k = 0; k < ms; ++k) {
        const double dp = lagged(ni - 1 - k) - lagged(k), w = s.porous_state().velocity[k];
        dp_max = std::max(dp_max, std::abs(dp));
        law_error = std::max(law_error, std::abs(law.resistance(w_prev[k]) * w - dp));
      }
      // Per-cell mass balance: |sum of the fluxes| / V.
      std::vector<double> div(m.cells(), 0.0);
      for (int f = 0; f < m.faces(); ++f) {
        if (m.minus[f] >= 0) div[m.minus[f]] += s.flux()[f];
        if (m.plus[f] >= 0) div[m.plus[f]] -= s.flux()[f];
      }
      for (int c = 0; c < m.cells(); ++c) worst = std::max(worst, std::abs(div[c]) / m.volume[c]);
    }
    law_error /= dp_max;
    // What leaves the fluid through the lower surface, enters through the upper; the skirt carries nothing.
    double lower = 0, upper = 0, skirt = 0, sum_pairs = 0;
    for (int i = 0; i < ni; ++i) {
      const int f = m.boundary_face(Side::South, i);
      const double out = PorousBaffle::outward(m, f) * (s.flux()[f] - s.grid_flux()[f]);
      (i < ms ? upper : i >= ni - ms ? lower : skirt) += out;
    }
    for (double Q : s.porous_state().flow) sum_pairs += Q;
    // The law between the loads' wall-face pressures (gradient of p^{n+1}) after 40 steps: the lag's share.
    const std::vector<double> pw = s.boundary_pressure(Side::South);
    double loads_error = 0, w_min = 1e9, w_max = -1e9;
    for (int k = 0; k < ms; ++k) {
      const double w = s.porous_state().velocity[k];
      loads_error = std::max(loads_error, std::abs(law.pressure_difference(w) - (pw[ni - 1 - k] - pw[k])) / dp_max);
      w_min = std::min(w_min, w), w_max = std::max(w_max, w);
    }
    std::printf(
        "porous disk, %s law, 40 steps at CFL 10: max |div| / V %.2e 1/s (U / first cell 50 1/s), "
        "through-flow %.6f m^3/s/rad (pairs %.6f, into the upper surface %.6f, skirt %.1e), "
        "w %.4f..%.4f m/s, step law error / max dp %.2e, law with the loads' wall pressures %.2e, "
        "pressure iterations %d\n",
        quadratic ? "quadratic" : "linear", worst, lower, sum_pairs, -upper, skirt, w_min, w_max, law_error,
        loads_error, rep.pressure_iterations);
    EXPECT_LT(worst, 1e-6);  // the pressure solve's tolerance 1e-12 of the flux norm
    EXPECT_NEAR(lower, sum_pairs, 1e-14);
    EXPECT_NEAR(-upper, sum_pairs, 1e-14);
    EXPECT_EQ(skirt, 0.0);
    EXPECT_GT(w_min, 0.05);  // the stream passes the fabric everywhere, from the lower to the upper surface
    EXPECT_LT(law_error, 1e-9);
    EXPECT_LT(loads_error, 1e-2);
  }
}

// The multigrid-CG iterations with the links on every level against the
// V-cycle of the 5-point part alone, on the C-9 case's grid (98 x 60, 45 cells
// per surface) around the inflated C-9 cap with its fabric's rated porosity,
// impulsively started at the descent rate, implicit predictor at CFL 10.
TEST(PorousCGrid, PressureIterationsWithLinksOnTheLevels) {
  grid::GridSettings gs;
  gs.cells_around = 98, gs.cells_out = 60;
  double mean[5] = {0, 0, 0, 0, 0};
  const char* names[5] = {"porous, multigrid, links in the CG operator only", "porous, multigrid, links on every level",
                          "porous, incomplete Cholesky", "solid, multigrid", "solid, incomplete Cholesky"};
  for (int variant : {1, 0, 2, 3, 4}) {
    FlowProperties p;
    p.predictor = Predictor::Implicit;
    p.pressure.method =
        variant == 2 || variant == 4 ? PressureMethod::ConjugateGradientIC : PressureMethod::ConjugateGradientMultigrid;
    p.pressure.links_in_preconditioner = variant == 1;
    const double rated_flow = variant >= 3 ? 0.0 : 0.508;
    Disk d(gs, spherical_cap(2.1336, M_PI / 3, 25, 0.0), p, porous_law_from_rating(rated_flow, 124.54, 0.0), 5.49);
    int total = 0, worst = 0;
    const int steps = 30;
    for (int n = 0; n < steps; ++n) {
      StepReport r = d.solver.advance(d.solver.stable_dt(10.0));
      total += r.pressure_iterations, worst = std::max(worst, r.pressure_iterations);
    }
    mean[variant] = double(total) / steps;
    std::printf("C-9 grid, %s: %.2f CG iterations per step (at most %d)\n", names[variant], mean[variant], worst);
  }
  EXPECT_LE(mean[1], mean[0]);  // the kept setting (links on every level) converges at least as fast
}

}  // namespace
