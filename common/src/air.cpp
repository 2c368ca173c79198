#include "cosim/common/air.hpp"

namespace cosim {

Air Air::from_kinematic(double density, double kinematic_viscosity) {
  Air a;
  a.density = density;
  a.kinematic_viscosity = kinematic_viscosity;
  a.dynamic_viscosity = density * kinematic_viscosity;
  return a;
}

Air Air::from_dynamic(double density, double dynamic_viscosity) {
  Air a;
  a.density = density;
  a.dynamic_viscosity = dynamic_viscosity;
  a.kinematic_viscosity = dynamic_viscosity / density;
  return a;
}

}  // namespace cosim
