// CALA force per unit radial length; derivation in docs/structure.md.
#include "cosim/structure/cala_loads.hpp"

#include <algorithm>
#include <cmath>

namespace cosim::structure {

HalfGoreAngle::HalfGoreAngle(int gores) {
  const double half_gore_angle = 3.14159265358979323846 / gores;
  sin = std::sin(half_gore_angle), cos = std::cos(half_gore_angle);
}

CalaLoad cala_load_per_length(double dp, double radius, double gore_width, double nx, double ny, int gores,
                              double hoop_stiffness, double psi_guess) {
  return cala_load_per_length(dp, radius, gore_width, nx, ny, HalfGoreAngle(gores), hoop_stiffness, psi_guess);
}

CalaLoad cala_load_per_length(double dp, double radius, double gore_width, double nx, double ny,
                              const HalfGoreAngle& half_gore, double hoop_stiffness, double psi_guess) {
  const double sin_h = half_gore.sin, cos_h = half_gore.cos;
  const double chord = 2.0 * std::max(radius, 0.0) * sin_h;  // c = 2 R sin(pi/N)
  CalaLoad out;
  out.bulge = solve_bulge_angle(gore_width, chord, dp, hoop_stiffness, psi_guess);
  // Pressure resultant of the two half-gores, each dp c/2 along its mid-gore
  // normal (sin phi e_r(+-pi/N) + cos phi e_y); their sum lies in the meridian.
  out.fr = dp * chord * cos_h * nx;
  out.fy = dp * chord * ny;
  // Hoop pull of the two horizontal members' chord-wise tension components.
  out.fr -= 2.0 * out.bulge.tension * out.bulge.cos_psi * sin_h;
  return out;
}

}  // namespace cosim::structure
