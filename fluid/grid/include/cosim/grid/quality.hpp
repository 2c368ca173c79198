// Cell quality of the C-grid, checked every step; a folded cell is reported
// with its index so the run can stop with where and when.
//
// Jacobian: the cross product of the two edges at each corner of a cell
// (x_xi y_eta - x_eta y_xi with unit computational spacing); a cell is folded
// when any corner's is <= 0. Scaled Jacobian: the same divided by the two edge
// lengths (sine of the corner angle). Wall angle: the angle between the first
// grid line off the wall and the wall tangent, as a deviation from 90 degrees.
// Skewness: equiangle skewness max((t_max - 90) / 90, (90 - t_min) / 90) over a
// cell's corner angles. Aspect ratio: longest over shortest edge of a cell.
#pragma once

#include "cosim/grid/structured_grid.hpp"
#include "cosim/grid/surface_curve.hpp"

#include <string>

namespace cosim::grid {

struct CellIndex {
  int i = -1, j = -1;
};

struct QualityReport {
  double min_jacobian = 0.0;  // [m^2], smallest corner cross product
  CellIndex min_jacobian_cell;
  double min_scaled_jacobian = 0.0;  // sine of the worst corner angle
  int folded_cells = 0;
  CellIndex first_folded_cell;
  double worst_wall_angle_deg = 0.0;  // |angle - 90|, away from the skirt edge
  int worst_wall_node = -1;
  double worst_skirt_angle_deg = 0.0;   // the same on and next to the skirt edge
  double worst_first_cell_error = 0.0;  // max |h - d| / d over the wall vertices
  double max_skewness = 0.0;
  CellIndex max_skewness_cell;
  double max_aspect_ratio = 0.0;
  CellIndex max_aspect_cell;
  bool folded() const { return folded_cells > 0; }
};

QualityReport assess_quality(const StructuredGrid& g, const SurfaceLayout& layout, double first_cell_m);

// The fold check alone (the corner Jacobians), cheap enough for every coupling
// iteration: folded_cells and first_folded_cell are set, the rest left at zero.
QualityReport find_folded_cells(const StructuredGrid& g);

// One line of a mesh-checker style report.
std::string format_quality(const QualityReport& q);

}  // namespace cosim::grid
