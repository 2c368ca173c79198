// Settings of the fluid's elliptic C-grid, read from the case file's
// "fluid.grid" section. Lengths in metres; ratios dimensionless.
// docs/grid.md lists every key with its default.
#pragma once

#include "cosim/common/config.hpp"

namespace cosim::grid {

// What the computational bottom edge (j = 0) wraps around.
enum class BodyKind {
  ThinShell,  // a midline from the apex (on the axis) to the skirt, given a thickness
  Solid,      // a closed surface from the axis above the body to the axis below it
};

struct GridSettings {
  BodyKind body = BodyKind::ThinShell;
  int cells_around = 70;  // ni: cells along the body surface (xi), axis to axis
  int cells_out = 60;     // nj: cells from the surface to the far field (eta)
  int skirt_cells = 8;    // thin shell: cells around the closed skirt edge

  double thickness_m = 0.02;         // thin shell thickness, offset +/- t/2 along the normal
  double far_field_radius_m = 30.0;  // radius of the far-field semicircle
  double far_field_offset_m = 0.0;   // far-field centre above the body's axial midpoint at generation
  double first_cell_m = 0.01;        // requested height of the first cell off the wall

  // Surface clustering (xi), as ratios of the first/last spacing to the mean
  // spacing of a uniform distribution along the midline (thin shell) or surface (solid).
  double apex_spacing_ratio = 0.5;
  double skirt_spacing_ratio = 0.15;
  double pole_spacing_ratio = 1.0;
  int interpolation_degree = 3;  // Lagrange degree of the midline resampling

  // Control functions and the solver.
  double control_decay = 0.3;  // a = b in exp(-a j) of the wall control (per cell)
  double relaxation = 1.2;     // line-SOR over-relaxation factor
  double tolerance = 1e-6;     // convergence, relative to first_cell_m
  int max_generate_iterations = 40000;
  int max_update_iterations = 2000;
  int continuation_steps = 0;  // thin shell generation from a flat disk; 0 = automatic
};

// Reads and validates a "fluid.grid" section; every error names the JSON path.
GridSettings parse(const Config& grid_section);

}  // namespace cosim::grid
