// The U.S. Standard Atmosphere, 1976 (NOAA, NASA, USAF; U.S. Government
// Printing Office, Washington D.C., 1976), its lower part: seven layers of
// linear molecular-scale temperature in geopotential altitude, from -5 km to
// 86 km geometric altitude. Pressure is hydrostatic (the standard's eqs. 33a
// for a temperature gradient and 33b for an isothermal layer), density the
// ideal gas with the standard's M0 and R*, rho = P M0 / (R* TM), and the
// dynamic viscosity Sutherland's law, mu = beta T^1.5 / (T + S), at the
// kinetic temperature T.
#pragma once

#include "cosim/common/air.hpp"

namespace cosim::us1976 {

// The range of geometric altitude this model covers [m]. Above 86 km the
// standard's air is no longer mixed (diffusive separation); it is not modelled.
inline constexpr double min_altitude_m = -5000.0;
inline constexpr double max_altitude_m = 86000.0;

// Geopotential altitude H [m'] of the geometric altitude z [m]:
// H = r0 z / (r0 + z), r0 = 6356766 m the standard's effective Earth radius.
double geopotential_altitude(double z);

// The standard atmosphere at geometric altitude z [m]; throws std::out_of_range
// naming the range when z is outside [min_altitude_m, max_altitude_m].
Air at_altitude(double z);

}  // namespace cosim::us1976
