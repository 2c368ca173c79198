// The air a case flies in: what the fluid's Navier–Stokes equations and the
// structure's line and payload drag need of it. One value for both
// participants (the case file's "air" section, docs/case-file.md).
#pragma once

#include <optional>

namespace cosim {

struct Air {
  double density = 0.0;              // rho [kg/m^3]
  double dynamic_viscosity = 0.0;    // mu [Pa s]
  double kinematic_viscosity = 0.0;  // nu = mu / rho [m^2/s]
  // Set when the air is the standard atmosphere at an altitude.
  std::optional<double> altitude;     // geometric altitude above mean sea level [m]
  std::optional<double> temperature;  // kinetic temperature [K]
  std::optional<double> pressure;     // static pressure [Pa]

  static Air from_kinematic(double density, double kinematic_viscosity);
  static Air from_dynamic(double density, double dynamic_viscosity);
};

}  // namespace cosim
