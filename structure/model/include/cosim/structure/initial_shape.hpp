// Initial shapes of the meridian (paper, "initial conditions"): the apex on the
// axis at the top, the canopy to the skirt, the suspension lines straight from
// the skirt to the payload on the axis at y = 0 (the paper's origin). All
// segments are at most their constructed length (unstretched), velocities zero.
#pragma once

#include "cosim/structure/parameters.hpp"

#include <vector>

namespace cosim::structure {

struct ChainShape {
  std::vector<double> x, y;  // canopy nodes apex..skirt, then line nodes [m]
  double payload_y = 0.0;    // [m]
};

// Lines straight at `line_angle` from the axis; a conical base whose generator
// makes `cone_angle` with the axis (equal to line_angle: the lines' cone
// continued); a spherical top tangent to the cone; the canopy's arc length
// equals the constructed radial length. Throws std::invalid_argument when the
// angles leave no room for the cone (arc length too short).
ChainShape cone_cap_shape(double radial_length, int canopy_nodes, double line_length, int line_nodes, double line_angle,
                          double cone_angle);

// The canopy straight from the apex at `canopy_angle` from the downward axis,
// the lines straight to the payload (0 gives the chain along the axis).
ChainShape hanging_shape(double radial_length, int canopy_nodes, double line_length, int line_nodes,
                         double canopy_angle);

ChainShape initial_shape(const MsdParameters& p);

}  // namespace cosim::structure
