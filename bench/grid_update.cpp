// Benchmark: the per-step update of the C-grid around
// the inflating half-scale C-9 canopy, at 70 x 60 (the paper's grid), 140 x 120
// and 280 x 240 cells. Each step moves the canopy along the committed shape
// sequence (configs/shapes/c9_inflation.h5, linear in time between frames) by
// one fluid time step dt = 1e-4 s during apex-first inflation (t = 0.6 s), as
// the coupled run does; the grid is generated once, then updated step by step.
// Prints the median and mean wall time per update, the median and mean
// sweeps and the share of updates accepted without a sweep, with the 0.5 ms
// target of the issue for 70 x 60; the first update after generation (no
// grid velocity yet for the extrapolated start: the boundary blend only) is
// printed separately, it is paid once per run.
//
// Usage: grid_update_bench [SHAPES.h5] [steps at 70x60, default 200] [levels, default 3] (--help)
#include "cosim/common/command_line.hpp"
#include "cosim/common/shape_sequence.hpp"
#include "cosim/grid/c_grid.hpp"
#include "shape_frames.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace cosim;
using namespace cosim::grid;
using cosim::bench::shape_at;

int main(int argc, char** argv) {
  std::string file = std::string(COSIM_SOURCE_DIR) + "/configs/shapes/c9_inflation.h5";
  int base_steps = 200, levels = 3;
  CLI::App app{"Wall time of one C-grid update of the inflating C-9 at 70 x 60, 140 x 120 and 280 x 240",
               "grid_update_bench"};
  app.add_option("SHAPES_H5", file, "the shape sequence (HDF5)")->check(CLI::ExistingFile)->capture_default_str();
  app.add_option("STEPS", base_steps, "updates at 70 x 60 (halved at each finer grid)")
      ->check(CLI::Range(1, 1000000000))
      ->capture_default_str();
  app.add_option("LEVELS", levels, "grids, from 70 x 60 doubling")->check(CLI::Range(1, 5))->capture_default_str();
  if (const int status = cosim::parse_command_line(app, argc, argv); status >= 0) return status;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  ShapeSequence shapes;
  try {
    shapes = read_shape_sequence(file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grid_update_bench: %s\n", e.what());
    return 1;
  }
  const double t0 = 0.6, dt = 1e-4;
  std::printf("grid update benchmark: C-9 inflation at t = %.2f s, dt = %.0e s per step (%s)\n", t0, dt, file.c_str());
  std::printf("%10s %8s %12s %12s %14s %12s %12s %14s\n", "cells", "steps", "median ms", "mean ms", "sweeps med/mean",
              "no sweep", "vs 0.5 ms", "1st update ms");
  double base_per_cell = 0.0;
  for (int level = 0; level < levels; ++level) {
    GridSettings s;
    s.cells_around = 70 << level;
    s.cells_out = 60 << level;
    s.skirt_cells = 8 << level;
    CGrid grid(s);
    double payload = 0.0;
    grid.generate(shape_at(shapes, t0, payload), payload);
    const int steps = std::max(10, base_steps >> level);
    std::vector<double> ms;
    std::vector<int> sweeps;
    SolveReport first;
    for (int n = 1; n <= steps; ++n) {
      const Meridian m = shape_at(shapes, t0 + n * dt, payload);
      const auto a = std::chrono::steady_clock::now();
      const SolveReport r = grid.update(m, payload);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
      sweeps.push_back(r.iterations);
      if (n == 1) first = r;
    }
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted[sorted.size() / 2];
    double mean = 0.0, mean_sweeps = 0.0, unswept = 0.0;
    for (double v : ms) mean += v / ms.size();
    for (int n : sweeps) mean_sweeps += static_cast<double>(n) / sweeps.size(), unswept += n == 0 ? 1.0 : 0.0;
    std::vector<int> sorted_sweeps = sweeps;
    std::sort(sorted_sweeps.begin(), sorted_sweeps.end());
    const int median_sweeps = sorted_sweeps[sorted_sweeps.size() / 2];
    const double per_cell = median / (s.cells_around * s.cells_out);
    if (level == 0) base_per_cell = per_cell;
    char cells[32], sweep_text[32];
    std::snprintf(cells, sizeof cells, "%dx%d", s.cells_around, s.cells_out);
    std::snprintf(sweep_text, sizeof sweep_text, "%d / %.2f", median_sweeps, mean_sweeps);
    std::printf("%10s %8d %12.3f %12.3f %14s %11.0f%% %11.2fx %14.1f", cells, steps, median, mean, sweep_text,
                100.0 * unswept / sweeps.size(), median / 0.5, ms.front());
    std::printf(" (%d sweeps%s)", first.iterations, first.converged ? "" : ", not converged");
    if (level > 0) std::printf("   cost per cell %.2fx the 70x60 one", per_cell / base_per_cell);
    std::printf("\n");
  }
  return 0;
}
