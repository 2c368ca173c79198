#include "cosim/grid/grid_settings.hpp"

#include <string>

namespace cosim::grid {

GridSettings parse(const Config& c) {
  GridSettings s;
  const std::string body = c.string_or("body", "thin_shell", {"thin_shell", "solid"});
  s.body = body == "solid" ? BodyKind::Solid : BodyKind::ThinShell;
  s.cells_around = static_cast<int>(c.integer_or("cells_around", s.cells_around, 8, 4000));
  s.cells_out = static_cast<int>(c.integer_or("cells_out", s.cells_out, 4, 4000));
  s.far_field_radius_m = c.real_or("far_field_radius_m", s.far_field_radius_m, Bounds::positive());
  s.far_field_offset_m = c.real_or("far_field_offset_m", s.far_field_offset_m);
  s.first_cell_m = c.real_or("first_cell_m", s.first_cell_m, Bounds::positive());
  if (s.body == BodyKind::ThinShell) {
    s.skirt_cells = static_cast<int>(c.integer_or("skirt_cells", s.skirt_cells, 2, 64));
    if ((s.cells_around - s.skirt_cells) % 2 != 0)
      throw c.error("skirt_cells",
                    "cells_around - skirt_cells must be even (upper and lower surfaces share "
                    "their nodes), got " +
                        std::to_string(s.cells_around) + " - " + std::to_string(s.skirt_cells));
    if ((s.cells_around - s.skirt_cells) / 2 < 4)
      throw c.error("cells_around", "leaves fewer than 4 cells on each surface of the shell");
    s.thickness_m = c.real_or("thickness_m", s.thickness_m, Bounds::positive());
    s.apex_spacing_ratio = c.real_or("apex_spacing_ratio", s.apex_spacing_ratio, {0.01, 4.0});
    s.skirt_spacing_ratio = c.real_or("skirt_spacing_ratio", s.skirt_spacing_ratio, {0.01, 4.0});
  } else {
    s.pole_spacing_ratio = c.real_or("pole_spacing_ratio", s.pole_spacing_ratio, {0.01, 4.0});
  }
  s.interpolation_degree = static_cast<int>(c.integer_or("interpolation_degree", s.interpolation_degree, 1, 7));
  s.control_decay = c.real_or("control_decay", s.control_decay, {0.02, 5.0});
  s.relaxation = c.real_or("relaxation", s.relaxation, {0.5, 1.95});
  s.tolerance = c.real_or("tolerance", s.tolerance, {1e-14, 1e-1});
  s.max_generate_iterations =
      static_cast<int>(c.integer_or("max_generate_iterations", s.max_generate_iterations, 1, 10000000));
  s.max_update_iterations =
      static_cast<int>(c.integer_or("max_update_iterations", s.max_update_iterations, 1, 10000000));
  s.continuation_steps = static_cast<int>(c.integer_or("continuation_steps", s.continuation_steps, 0, 10000));
  if (s.far_field_radius_m <= 10.0 * s.first_cell_m)
    throw c.error("far_field_radius_m",
                  "must be well beyond the first cell (" + std::to_string(s.first_cell_m) + " m)");
  return s;
}

}  // namespace cosim::grid
