// cgrid SHAPES [--case CASE.json] [--set key=value ...] --out grid.h5
//
// Builds the fluid's C-grid for every frame of a shape sequence (the format the
// prescribed-shape stub reads), generating the first frame from scratch and
// updating frame to frame as the fluid solver does, prints a mesh-checker
// style quality report per frame and writes grid.h5 (/grid/x, /grid/y:
// frames x (ni+1) x (nj+1) vertices [m]). Exits 1 if any frame has a folded
// cell, 2 on a usage or input error.
#include "cosim/common/command_line.hpp"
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

int main(int argc, char** argv) {
  using namespace cosim;
  using namespace cosim::grid;
  std::string shapes_file, case_file, out_file;
  std::vector<std::string> overrides;
  CLI::App app{
      "Builds the fluid's C-grid for every frame of a shape sequence and reports its quality.\n"
      "Grid settings come from the case file's fluid.grid section (defaults otherwise); the payload\n"
      "position, when the shapes file has one, moves the far field. Exit status: 0, 1 a folded cell,\n"
      "2 bad usage or input.",
      "cgrid"};
  app.add_option("SHAPES.h5", shapes_file, "the shape sequence (the prescribed-shape stub's format)")->required();
  app.add_option("--case", case_file, "the case file whose fluid.grid section sets the grid")->type_name("CASE.json");
  app.add_option("--set", overrides, "override a grid setting (fluid.grid.KEY=VALUE), in the key's unit")
      ->type_name("PATH=VALUE")
      ->expected(1)
      ->take_all()
      ->allow_extra_args(false);
  app.add_option("--out", out_file, "the grid file: /grid/x, /grid/y [m] per frame")->type_name("GRID.h5")->required();
  if (const int status = parse_command_line(app, argc, argv); status >= 0) return status;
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
