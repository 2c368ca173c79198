// The kinematic viscosity the momentum's viscous terms see [m^2/s]: the
// molecular value alone (laminar), or, with a turbulence model
// (cosim/physics/spalart_allmaras.hpp), the effective nu + nu_t at each face
// (the viscous fluxes) and each cell (the axisymmetric hoop stress). A double
// converts to the molecular form, so laminar callers pass a scalar nu and
// compute exactly as with a uniform viscosity.
#pragma once

#include <vector>

namespace cosim::flow {

struct Viscosity {
  Viscosity(double nu) : molecular(nu) {}  // NOLINT(google-explicit-constructor): laminar callers pass nu
  Viscosity(double nu, const std::vector<double>& effective_at_faces, const std::vector<double>& effective_at_cells)
      : molecular(nu), face(&effective_at_faces), cell(&effective_at_cells) {}

  double at_face(int f) const { return face ? (*face)[f] : molecular; }
  double at_cell(int c) const { return cell ? (*cell)[c] : molecular; }

  double molecular;
  const std::vector<double>* face = nullptr;  // nu + nu_t by face; null: the molecular value everywhere
  const std::vector<double>* cell = nullptr;  // nu + nu_t by cell
};

}  // namespace cosim::flow
