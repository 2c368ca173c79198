// fluid_step: median wall time of one fluid step (grid update included) on the
// C-grid around the rigid, inflated half-scale C-9 canopy descending at
// 18 ft/s (5.49 m/s), at 70 x 60, 140 x 120 and 280 x 240 cells (a
// geometrically similar family, docs/grid.md "Refining a grid"); prints the
// cost per cell relative to 70 x 60 (target: <= 2 ms at 70 x 60,
// within 2x per cell at the finer grids). Numbers: docs/validation.md.
//   fluid_step [steps per grid = 100] [max level = 3]
// Environment: BENCH_TRANSLATE=1 translates the initial grid rigidly instead of
// CGrid::update (the rigid canopy: exact, and times the fluid alone);
// BENCH_VERBOSE=K prints every K-th step (C_D on the nominal area S0 = pi 2.1336^2,
// dt, the largest speed and its cell, pressure iterations); BENCH_CFL (0.5),
// BENCH_DT (fixed step), BENCH_T_END (stop at this time), BENCH_IC=1 (CG+IC
// instead of the multigrid, the case-file default).
#include "cosim/common/command_line.hpp"
#include "cosim/flow/ale_solver.hpp"
#include "cosim/grid/c_grid.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace cosim;

int main(int argc, char** argv) {
  int steps = 100, levels = 3;
  CLI::App app{"Median wall time of one fluid step around the rigid C-9 at 70 x 60, 140 x 120 and 280 x 240",
               "fluid_step_bench"};
  app.add_option("STEPS", steps, "steps per grid")->check(CLI::Range(1, 1000000000))->capture_default_str();
  app.add_option("LEVELS", levels, "grids, from 70 x 60 doubling")->check(CLI::Range(1, 5))->capture_default_str();
  app.footer("Environment: BENCH_TRANSLATE, BENCH_VERBOSE=K, BENCH_CFL, BENCH_DT [s], BENCH_T_END [s], BENCH_IC=1 "
             "(the comment at the top of bench/fluid_step.cpp).");
  if (const int status = cosim::parse_command_line(app, argc, argv); status >= 0) return status;
  const double descent = -5.4864, rho = 1.225, nu = 1.5e-5;
  double base_per_cell = 0;
  const int every = std::getenv("BENCH_VERBOSE") ? std::max(1, std::atoi(std::getenv("BENCH_VERBOSE"))) : 0;
  const bool verbose = every > 0;
  for (int level = 0; level < levels; ++level) {
    int f = 1 << level;
    grid::GridSettings s;
    s.cells_around = 70 * f, s.cells_out = 60 * f, s.first_cell_m = 0.01 / f, s.far_field_radius_m = 30;
    s.skirt_cells = 8 * f, s.control_decay = 0.3 / f;  // geometrically similar family
    grid::CGrid cg(s);
    Meridian canopy = spherical_cap(2.1336, 60 * M_PI / 180, 25, 0.0);
    cg.generate(canopy, -5.0);
    flow::FlowProperties p;
    p.density = rho, p.kinematic_viscosity = nu;
    p.pressure.method = std::getenv("BENCH_IC") ? flow::PressureMethod::ConjugateGradientIC
                                                : flow::PressureMethod::ConjugateGradientMultigrid;
    flow::AleFlowSolver solver(cg.grid(), grid::Geometry::Axisymmetric, p);
    auto& bc = solver.boundaries();
    bc[flow::Side::West].kind = bc[flow::Side::East].kind = flow::BoundaryKind::Axis;
    bc[flow::Side::South].kind = flow::BoundaryKind::Wall;
    bc[flow::Side::North].kind = flow::BoundaryKind::FarField;
    std::fill(bc[flow::Side::South].v.begin(), bc[flow::Side::South].v.end(), descent);
    int nc = solver.mesh().cells();
    // As the fluid executable starts: the flow at rest, projected onto the moving
    // wall (the potential flow of the impulsive start), not an impulsive first step.
    solver.initialise(std::vector<double>(nc, 0.0), std::vector<double>(nc, 0.0), 0.0);
    if (verbose) {  // worst non-orthogonality: angle between S and the centre-to-centre vector
      const auto& m = solver.mesh();
      double worst = 0;
      int wf = 0;
      for (int f = 0; f < m.faces(); ++f) {
        int a = m.minus[f], b = m.plus[f];
        if (a < 0 || b < 0) continue;
        double dx = m.xc[b] - m.xc[a], dy = m.yc[b] - m.yc[a];
        double c = (dx * m.sx[f] + dy * m.sy[f]) / std::hypot(dx, dy) / std::hypot(m.sx[f], m.sy[f]);
        double ang = std::acos(std::min(1.0, c)) * 180 / M_PI;
        if (ang > worst) worst = ang, wf = f;
      }
      std::printf("worst non-orthogonality %.1f deg at face %d (%.3f, %.3f)\n", worst, wf, m.fx[wf], m.fy[wf]);
    }
    std::vector<double> times, grid_times;
    double y = 0;
    grid::StructuredGrid translated;
    const double t_end = std::getenv("BENCH_T_END") ? std::atof(std::getenv("BENCH_T_END")) : 1e300;
    for (int n = 0; n < steps && solver.time() < t_end; ++n) {
      auto t0 = std::chrono::steady_clock::now();
      static const double cfl = std::getenv("BENCH_CFL") ? std::atof(std::getenv("BENCH_CFL")) : 0.5;
      double dt = solver.stable_dt(cfl, std::abs(descent));
      if (std::getenv("BENCH_DT")) dt = std::atof(std::getenv("BENCH_DT"));
      y += descent * dt;
      Meridian moved = canopy;
      for (double& v : moved.y) v += y;
      if (std::getenv("BENCH_TRANSLATE")) {
        translated = cg.grid();
        for (double& v : translated.y) v += y;
      } else {
        cg.update(moved, -5.0 + y);
      }
      auto t1 = std::chrono::steady_clock::now();
      solver.move_grid(std::getenv("BENCH_TRANSLATE") ? translated : cg.grid());
      flow::StepReport rep = solver.advance(dt);
      if (verbose && (n + 1) % every == 0) {
        const auto& m = solver.mesh();
        flow::WallForce wf = solver.wall_force(flow::Side::South);
        double drag = 2 * M_PI * (wf.pressure_y + wf.viscous_y);
        double cd = drag / (0.5 * rho * descent * descent * M_PI * 2.1336 * 2.1336);
        int worst = 0;
        double vmax = 0;
        for (int c = 0; c < nc; ++c) {
          double sp = std::hypot(solver.u()[c], solver.v()[c]);
          if (sp > vmax) vmax = sp, worst = c;
        }
        std::printf(
            "C_D(S0) %.4f  step %4d t %.4e dt %.3e |u|max %9.3f at (%d,%d) r=%.3f y=%.3f p=%.3e  it %d res %.1e div "
            "%.1e\n",
            cd, n + 1, solver.time(), dt, vmax, worst / m.nj, worst % m.nj, m.xc[worst], m.yc[worst], solver.p()[worst],
            rep.pressure_iterations, rep.pressure_residual, rep.max_divergence);
        std::fflush(stdout);
      }
      auto t2 = std::chrono::steady_clock::now();
      times.push_back(std::chrono::duration<double, std::milli>(t2 - t0).count());
      grid_times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    std::sort(times.begin(), times.end()), std::sort(grid_times.begin(), grid_times.end());
    double med = times[times.size() / 2], per_cell = med / nc;
    if (level == 0) base_per_cell = per_cell;
    std::printf("%4d x %-4d  median step %8.3f ms (grid update %7.3f ms)  %.3f us/cell  ratio to 70x60 %.2f\n",
                s.cells_around, s.cells_out, med, grid_times[grid_times.size() / 2], 1e3 * per_cell,
                per_cell / base_per_cell);
  }
}
