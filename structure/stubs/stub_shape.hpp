// Canopy shapes for the structure-side stubs, read from a case-file section:
//   {"type": "cap",    "length_m": L, "half_angle_deg": a, "nodes": n, "apex_y_m": y0}
//   {"type": "sphere", "radius_m": R, "nodes": n, "centre_y_m": yc}
//   {"type": "points", "x_m": [...], "y_m": [...]}
#pragma once

#include "cosim/common/config.hpp"
#include "cosim/common/geometry.hpp"

namespace cosim::stubs {

Meridian parse_shape(const Config& shape);

// Axial force of a pressure difference on an axisymmetric surface [N]:
// F_y = integral of dp * 2 pi r dr along the meridian, exact for dp and r
// linear on each segment. dp is lower minus upper (the left side of the
// apex-to-skirt direction is "upper"), so a uniform dp on any canopy gives
// dp * pi * R_skirt^2.
double axial_pressure_force(const std::vector<double>& r, const std::vector<double>& dp);

}  // namespace cosim::stubs
