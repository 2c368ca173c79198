// The fluid's C-grid around the canopy (or a solid body): generation from
// scratch and the per-step update. This is the interface the fluid solver uses.
//
//   CGrid grid(parse(config.section("fluid").section("grid")));
//   grid.generate(structure_midline, payload_y);        // once
//   ... each step: grid.update(midline_at_t_n+1, payload_y_n+1);
//       flow::swept_face_volumes(grid.previous(), grid.grid(), ...);  // the fluid's GCL geometry
//       assess_quality(grid.grid(), grid.layout(), ...);
#pragma once

#include "cosim/common/geometry.hpp"
#include "cosim/grid/boundary.hpp"
#include "cosim/grid/elliptic_solver.hpp"
#include "cosim/grid/grid_settings.hpp"
#include "cosim/grid/structured_grid.hpp"
#include "cosim/grid/surface_curve.hpp"

#include <optional>

namespace cosim::grid {

class CGrid {
 public:
  explicit CGrid(const GridSettings& settings);

  // Builds the grid from nothing for `body` (the structure's canopy nodes from
  // the apex, or a solid surface from axis to axis). The far field is centred
  // far_field_offset_m above the body's axial midpoint unless a centre is
  // given; it then moves with payload_y. Thin shells are reached by
  // continuation from a flat disk (the update path), solids from straight lines.
  SolveReport generate(const Meridian& body, double payload_y = 0.0,
                       std::optional<double> far_field_centre_y = std::nullopt);

  // Moves the grid to a new body shape and payload position: new wall and far
  // field, start from the previous grid moved on by the last step's vertex
  // displacement and control change (when the wall motion is predictable from
  // it) plus the blend of the boundary's departure, else plus the blended
  // boundary motion; elliptic re-solve with the controls (docs/grid.md). The grid before the call
  // stays available as previous(). Bounded by max_update_iterations.
  SolveReport update(const Meridian& body, double payload_y);

  const StructuredGrid& grid() const { return grid_; }
  const StructuredGrid& previous() const { return previous_; }
  const SurfaceLayout& layout() const { return layout_; }
  const GridSettings& settings() const { return settings_; }
  const WallControl& control() const { return control_; }
  FarField far_field() const { return far_; }
  // The resampled midline (thin shell) or surface (solid) of the current grid.
  const Meridian& surface_nodes() const { return resampled_; }
  // Restart: everything an update leaves to the next (saved or loaded); the
  // settings and the layout are generate()'s, which a restart runs again.
  void archive(StateArchive& a);

 private:
  void set_wall(const Meridian& resampled);
  void predict_motion();
  void extrapolated_start(double far_shift);
  void record_step(double far_shift, bool converged);

  GridSettings settings_;
  SolverOptions options_;
  EllipticSolver solver_;
  SurfaceLayout layout_;
  StructuredGrid grid_, previous_;
  WallControl control_;
  FarField far_;
  double far_anchor_ = 0.0;  // far-field centre minus payload position
  Meridian resampled_;
  // The last two updates' vertex displacements, control changes and
  // far-field translations (the grid's own velocity times dt), for the
  // extrapolated start of the next update, and that extrapolation.
  StructuredGrid step_, prior_step_, motion_, predicted_;
  WallControl control_step_, prior_control_step_, control_motion_, previous_control_;
  double far_step_ = 0.0, prior_far_step_ = 0.0, far_motion_ = 0.0;
  bool has_step_ = false, has_prior_step_ = false;
  bool generated_ = false;
};

}  // namespace cosim::grid
