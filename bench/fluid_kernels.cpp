// fluid_kernels: wall time of the fluid's kernels on one thread and on more
// (fluid.threads, docs/fluid.md "Threads"), on the coupled C-9 case's grid:
// the porous thin shell at 98 x 60 (or the size given) around the inflating
// canopy of configs/shapes/c9_inflation.h5 from t = 0.6 s, steps of 1e-3 s,
// the implicit predictor. The flow is first advanced `warm` steps on one
// thread; then each kernel is called `repeats` times on that state for each
// thread count, and the median and the fastest call are printed (the fastest
// is the one least disturbed by other jobs on a shared machine).
//
//   fluid_kernels [repeats = 200] [threads = 2] [cells_around = 98] [cells_out = 60] [warm = 30]
//
// Kernels: the grid update (CGrid::update from the same start each time), the
// metrics (update_mesh), the explicit momentum rate (momentum_rate, its
// gradients and limiter), the implicit predictor's line sweeps
// (ImplicitMomentum::solve), one pressure solve (set_operator with the
// fabric's links and PressureSolver::solve from zero to the case's 1e-9), and
// a whole ALE step (AleFlowSolver::advance from a checkpoint).
#include "cosim/common/command_line.hpp"
#include "cosim/common/shape_sequence.hpp"
#include "cosim/common/threads.hpp"
#include "cosim/flow/ale_solver.hpp"
#include "cosim/flow/implicit_momentum.hpp"
#include "cosim/flow/momentum.hpp"
#include "cosim/flow/porous_wall.hpp"
#include "cosim/flow/pressure_solver.hpp"
#include "cosim/flow/projection.hpp"
#include "cosim/grid/c_grid.hpp"
#include "shape_frames.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

using namespace cosim;
using cosim::bench::shape_at;

namespace {

struct Timing {
  double median_ms = 0, fastest_ms = 0;
};

Timing time_calls(int repeats, const std::function<void()>& call) {
  std::vector<double> ms;
  for (int k = 0; k < repeats; ++k) {
    const auto a = std::chrono::steady_clock::now();
    call();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms.front()};
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 200, threads = 2, ni = 98, nj = 60, warm = 30;
  CLI::App app{"Wall time of the fluid's kernels on one thread and on more, on the C-9's porous 98 x 60 grid",
               "fluid_kernels_bench"};
  app.add_option("REPEATS", repeats, "calls of each kernel per thread count")->check(CLI::Range(1, 1000000000))
      ->capture_default_str();
  app.add_option("THREADS", threads, "the largest thread count")->check(CLI::Range(1, 256))->capture_default_str();
  app.add_option("CELLS_AROUND", ni, "cells around the canopy")->check(CLI::Range(8, 4096))->capture_default_str();
  app.add_option("CELLS_OUT", nj, "cells outward")->check(CLI::Range(4, 4096))->capture_default_str();
  app.add_option("WARM", warm, "steps of 1e-3 s from t = 0.6 s before the kernels are timed")
      ->check(CLI::Range(0, 1000000000))
      ->capture_default_str();
  if (const int status = cosim::parse_command_line(app, argc, argv); status >= 0) return status;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const ShapeSequence shapes = read_shape_sequence(std::string(COSIM_SOURCE_DIR) + "/configs/shapes/c9_inflation.h5");
  const double t0 = 0.6, dt = 1e-3, rho = 1.225, nu = 1.5e-5;
  grid::GridSettings gs;
  gs.cells_around = ni, gs.cells_out = nj, gs.tolerance = 1e-4;
  grid::CGrid cg(gs);
  double payload = 0;
  cg.generate(shape_at(shapes, t0, payload), payload);
  flow::FlowProperties props;
  props.density = rho, props.kinematic_viscosity = nu, props.predictor = flow::Predictor::Implicit;
  props.implicit_tolerance = 1e-3;
  flow::AleFlowSolver solver(cg.grid(), grid::Geometry::Axisymmetric, props);
  auto& bc = solver.boundaries();
  bc[flow::Side::West].kind = bc[flow::Side::East].kind = flow::BoundaryKind::Axis;
  bc[flow::Side::South].kind = flow::BoundaryKind::Wall;
  bc[flow::Side::North].kind = flow::BoundaryKind::FarField;
  solver.set_porous_baffle(flow::PorousBaffle(flow::porous_law_from_rating(0.508, 124.54, 0.0),
                                              flow::thin_shell_pairs(solver.mesh(), cg.layout().surface_cells)));
  const int nc = solver.mesh().cells();
  solver.initialise(std::vector<double>(nc, 0.0), std::vector<double>(nc, 0.0), t0);
  // The wall moves with the shapes: its velocity by the difference of the midline over the step.
  auto step = [&](int n) {
    double y1 = 0;
    const Meridian after = shape_at(shapes, t0 + n * dt, y1);
    cg.update(after, y1);
    solver.move_grid(cg.grid());
    flow::BoundarySide& wall = solver.boundaries()[flow::Side::South];
    const grid::StructuredGrid &a = cg.previous(), &b = cg.grid();
    for (int k = 0; k < solver.mesh().side_faces(flow::Side::South); ++k) {
      const int v0 = k, v1 = k + 1;  // the wall face between wall vertices k and k + 1
      wall.u[k] = 0.5 * ((b.X(v0, 0) - a.X(v0, 0)) + (b.X(v1, 0) - a.X(v1, 0))) / dt;
      wall.v[k] = 0.5 * ((b.Y(v0, 0) - a.Y(v0, 0)) + (b.Y(v1, 0) - a.Y(v1, 0))) / dt;
    }
    return solver.advance(dt);
  };
  set_compute_threads(1);
  flow::StepReport last;
  for (int n = 1; n <= warm; ++n) last = step(n);
  std::printf(
      "fluid kernels: C-9 porous thin shell %d x %d, t = %.3f s after %d steps of %.0e s "
      "(last: %d pressure iterations, %d momentum sweeps)\n",
      ni, nj, solver.time(), warm, dt, last.pressure_iterations, last.momentum_sweeps);

  // The state every kernel starts from.
  const grid::CGrid grid_start = cg;
  const flow::FlowState flow_start = solver.checkpoint();
  const flow::FvMesh mesh = solver.mesh();
  std::vector<double> rel(mesh.faces());
  for (int f = 0; f < mesh.faces(); ++f) rel[f] = solver.flux()[f] - solver.grid_flux()[f];
  flow::MomentumWorkspace work;
  std::vector<double> ru, rv, du, dv;
  flow::momentum_rate(mesh, solver.boundaries(), nu, rel, solver.u(), solver.v(), work, ru, rv);
  for (int c = 0; c < nc; ++c) ru[c] *= dt, rv[c] *= dt;
  flow::ImplicitMomentum implicit;
  implicit.assemble(mesh, nu, dt, rel);
  // A pressure problem of the step's size: the divergence of the predictor's fluxes.
  flow::PorousBaffle baffle = solver.porous_baffle();
  std::vector<double> gpx(nc, 0.0), gpy(nc, 0.0), fluxes = solver.flux(), div;
  const std::vector<flow::PressureLink> links = baffle.prepare(mesh, solver.p(), gpx, gpy, dt / rho, solver.porous_state(), fluxes);
  flow::predictor_fluxes(mesh, solver.boundaries(), solver.u(), solver.v(), solver.p(), gpx, gpy, dt / rho,
                         solver.grid_flux(), fluxes);
  flow::divergence(mesh, fluxes, div);
  for (double& d : div) d = -d;
  double reference = 0;
  for (double F : fluxes) reference += F * F;
  reference = std::sqrt(reference);
  flow::PressureSolver pressure(flow::PressureSolverSettings{});
  int pressure_iterations = 0;

  struct Kernel {
    const char* name;
    std::function<void()> call;
  };
  flow::FvMesh mesh_copy = mesh;
  grid::CGrid g = grid_start;
  double y_next = 0;
  const Meridian next_shape = shape_at(shapes, t0 + (warm + 1) * dt, y_next);
  std::vector<Kernel> kernels = {
      {"grid update (elliptic)",
       [&] {
         g = grid_start;
         g.update(next_shape, y_next);
       }},
      {"metrics (update_mesh)", [&] { flow::update_mesh(grid_start.grid(), mesh_copy); }},
      {"momentum rate (explicit part)",
       [&] { flow::momentum_rate(mesh, solver.boundaries(), nu, rel, solver.u(), solver.v(), work, du, dv); }},
      {"implicit predictor sweeps", [&] { implicit.solve(ru, rv, du, dv, 1e-3, 200); }},
      {"pressure solve (CG + multigrid)",
       [&] {
         pressure.set_operator(mesh, links);
         std::vector<double> q(nc, 0.0);
         pressure_iterations = pressure.solve(div, q, reference).iterations;
       }},
      {"whole ALE step (advance)",
       [&] {
         solver.restore(flow_start);
         solver.move_grid(g.grid());  // the grid kernel's update: the next step's grid
         solver.advance(dt);
       }},
  };
  std::printf("%-34s %8s %12s %12s %9s\n", "kernel", "threads", "median ms", "fastest ms", "speed-up");
  for (const Kernel& k : kernels) {
    Timing one;
    for (int t : {1, threads}) {
      set_compute_threads(t);
      k.call();  // warm the caches and the thread pool
      const Timing tm = time_calls(repeats, k.call);
      if (t == 1) one = tm;
      std::printf("%-34s %8d %12.4f %12.4f", k.name, t, tm.median_ms, tm.fastest_ms);
      if (t != 1) std::printf(" %5.2f (fastest %4.2f)", one.median_ms / tm.median_ms, one.fastest_ms / tm.fastest_ms);
      std::printf("\n");
      if (t == threads) break;
    }
  }
  std::printf("(the pressure solve from zero took %d iterations)\n", pressure_iterations);
  return 0;
}
