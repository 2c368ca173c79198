// CALA conversion of the pressure difference into a force per unit radial
// length on one radial (paper, MSD Model section: CALAx, CALAy of eqs (3)-(4)).
//
// Per radial, from the two half-gores on either side, in the meridian plane
// (r outward, y up), with n = (sin phi, cos phi) the canopy normal:
//
//   f = dp c (cos(pi/N) sin(phi), cos(phi))  -  2 T cos(psi) sin(pi/N) (1, 0)
//
// The first term is the pressure resultant on the two half-gores (dp times the
// chord, along the mid-gore normals); the second is the horizontal members'
// hoop pull toward the axis (it cancels around a ring, so the axial resultant
// is dp c cos(phi) per unit length whatever psi is). Derivation and assumptions:
// docs/structure.md, "CALA loads".
#pragma once

#include "cosim/structure/bulge_angle.hpp"

namespace cosim::structure {

struct CalaLoad {
  double fr = 0.0, fy = 0.0;  // force per unit radial length [N/m]
  BulgeSolution bulge;        // psi and horizontal-member tension at this station
};

// sin and cos of the half-gore angle pi/N: the same at every station of a
// canopy, so a model computes them once.
struct HalfGoreAngle {
  explicit HalfGoreAngle(int gores);
  double sin = 0.0, cos = 1.0;
};

// dp [Pa]; radius R [m] of the radial here; w constructed gore width [m];
// (nx, ny) unit normal; the half-gore angle of N gores; hoop_stiffness E_h
// [N/m]; psi_guess as for solve_bulge_angle.
CalaLoad cala_load_per_length(double dp, double radius, double gore_width, double nx, double ny,
                              const HalfGoreAngle& half_gore, double hoop_stiffness, double psi_guess = -1.0);
// The same for N gores.
CalaLoad cala_load_per_length(double dp, double radius, double gore_width, double nx, double ny, int gores,
                              double hoop_stiffness, double psi_guess = -1.0);

}  // namespace cosim::structure
