// cgrid SHAPES [--case CASE.json] [--set key=value ...] --out grid.h5
//
// Builds the fluid's C-grid for every frame of a shape sequence (the format the
// prescribed-shape stub reads), generating the first frame from scratch and
// updating frame to frame as the fluid solver does, prints a mesh-checker
// style quality report per frame and writes grid.h5 (/grid/x, /grid/y:
// frames x (ni+1) x (nj+1) vertices [m]). Exits 1 if any frame has a folded
// cell, 2 on a usage or input error.
#include "cosim/common/config.hpp"
#include "cosim/common/shape_sequence.hpp"
#include "cosim/grid/c_grid.hpp"
#include "cosim/grid/grid_file.hpp"
#include "cosim/grid/quality.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

void usage() {
  std::fprintf(stderr,
               "usage: cgrid SHAPES.h5 [--case CASE.json] [--set fluid.grid.KEY=VALUE ...] --out GRID.h5\n"
               "  Grid settings come from the case file's fluid.grid section (defaults otherwise);\n"
               "  the payload position, when the shapes file has one, moves the far field.\n");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cosim;
  using namespace cosim::grid;
  std::string shapes_file, case_file, out_file;
  std::vector<std::string> overrides;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if ((arg == "--case" || arg == "--out" || arg == "--set") && a + 1 < argc) {
      (arg == "--case"  ? case_file
       : arg == "--out" ? out_file
                        : (overrides.emplace_back(), overrides.back())) = argv[++a];
    } else if (arg == "-h" || arg == "--help") {
      usage();
      return 0;
    } else if (!arg.empty() && arg[0] != '-' && shapes_file.empty()) {
      shapes_file = arg;
    } else {
      usage();
      return 2;
    }
  }
  if (shapes_file.empty() || out_file.empty()) {
    usage();
    return 2;
  }
  try {
    Config root = case_file.empty() ? Config::from_json(nlohmann::json::object(), "<defaults>")
                                    : Config::load(case_file, overrides);
    if (case_file.empty() && !overrides.empty()) {
      nlohmann::json doc = nlohmann::json::object();
      for (const auto& o : overrides) apply_override(doc, o);
      root = Config::from_json(doc, "<--set>");
    }
    const Config grid_section = root.optional_section("fluid").optional_section("grid");
    const GridSettings settings = parse(grid_section);
    grid_section.check_unknown();

    const ShapeSequence shapes = read_shape_sequence(shapes_file);
    CGrid grid(settings);
    GridFile out(out_file, grid.layout(), settings.cells_out);
    std::printf("cgrid: %s, %zu frames of %zu nodes; grid %d x %d cells, %s\n", shapes_file.c_str(), shapes.frames(),
                shapes.nodes(), settings.cells_around, settings.cells_out,
                settings.body == BodyKind::Solid ? "solid body" : "thin shell");
    int folded_frames = 0;
    for (std::size_t f = 0; f < shapes.frames(); ++f) {
      Meridian body;
      body.r = shapes.x[f];
      body.y = shapes.y[f];
      const double payload = shapes.payload_position.empty() ? 0.0 : shapes.payload_position[f];
      const auto t0 = std::chrono::steady_clock::now();
      const SolveReport r = f == 0 ? grid.generate(body, payload) : grid.update(body, payload);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      const QualityReport q = assess_quality(grid.grid(), grid.layout(), settings.first_cell_m);
      out.append(shapes.time[f], grid.grid(), r.iterations, q);
      std::printf("frame %3zu  t %7.4f s  %s %5d sweeps %8.1f ms  %s%s\n", f, shapes.time[f],
                  f == 0 ? "generate" : "update  ", r.iterations, ms, format_quality(q).c_str(),
                  r.converged ? "" : "  NOT CONVERGED");
      if (q.folded()) {
        ++folded_frames;
        std::printf("           FOLDED: %d cells, first at cell (i=%d, j=%d)\n", q.folded_cells, q.first_folded_cell.i,
                    q.first_folded_cell.j);
      }
    }
    std::printf("cgrid: wrote %s; %d of %zu frames with folded cells\n", out_file.c_str(), folded_frames,
                shapes.frames());
    return folded_frames > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cgrid: %s\n", e.what());
    return 2;
  }
}
