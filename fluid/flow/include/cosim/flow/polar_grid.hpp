// An algebraic alternative to the elliptic C-grid for a star-shaped solid body
// (a sphere): straight rays from the body's centre through each surface node
// to a far-field semicircle of the same centre, vertices geometrically
// stretched from the requested first-cell height. Same topology and layout as
// the C-grid (j = 0 wall, j = nj far field, i = 0 / ni on the axis); exactly
// orthogonal for a sphere; a rigid translation of the body translates it exactly.
// Selected by "grid_generator": "polar" in the fluid section.
#pragma once

#include "cosim/common/geometry.hpp"
#include "cosim/grid/structured_grid.hpp"

namespace cosim::flow {

// surface: the ni + 1 wall points from the axis above to the axis below.
grid::StructuredGrid polar_grid(const Meridian& surface, double centre_y, double first_cell_m, double far_radius_m,
                                int nj);

}  // namespace cosim::flow
