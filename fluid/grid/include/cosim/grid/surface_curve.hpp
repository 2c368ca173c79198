// The body surface: row j = 0 of the C-grid.
//
// Thin shell: the structure's midline (apex -> skirt) is resampled at fixed
// normalised arc lengths sigma_k (Lagrange polynomials, coupler's mapping),
// offset by +/- thickness/2 along its normal and closed around the skirt by a
// semicircle: i = 0..m upper surface apex -> skirt, i = m..ni - m the skirt edge,
// i = ni - m..ni lower surface skirt -> apex, with upper node k and lower node
// ni - k on the same midline point. Solid body: the surface from the axis above
// to the axis below, resampled at sigma_i, i = 0..ni.
#pragma once

#include "cosim/common/geometry.hpp"
#include "cosim/grid/grid_settings.hpp"

#include <vector>

namespace cosim::grid {

struct SurfaceLayout {
  BodyKind body = BodyKind::ThinShell;
  int ni = 0;
  int surface_cells = 0;      // m: cells along one surface of the shell (solid: ni)
  std::vector<double> sigma;  // normalised midline arc length of the CFD surface nodes, m + 1 values

  int upper_node(int k) const { return k; }       // midline node k on the upper surface
  int lower_node(int k) const { return ni - k; }  // and on the lower surface (thin shell)
  // True for wall nodes on the skirt closure or next to it (thin shell only).
  bool near_skirt_edge(int i, int margin = 1) const {
    return body == BodyKind::ThinShell && i >= surface_cells - margin && i <= ni - surface_cells + margin;
  }
};

// The layout the settings ask for: node counts and the clustered sigma_k.
SurfaceLayout make_layout(const GridSettings& s);

// The structure's curve resampled at layout.sigma (apex forced onto the axis).
Meridian resample_body(const Meridian& structure_curve, const SurfaceLayout& layout, int degree);

// Wall row (ni + 1 points) from a resampled midline (thin shell) or surface (solid).
void wall_points(const Meridian& resampled, const SurfaceLayout& layout, double thickness_m, std::vector<double>& r,
                 std::vector<double>& y);

// Unit tangents (d/ds) of a resampled thin-shell midline at its nodes; the apex
// tangent is radial (mirror symmetry), the skirt tangent one-sided, second order.
void midline_tangents(const Meridian& midline, std::vector<double>& tr, std::vector<double>& ty);

}  // namespace cosim::grid
