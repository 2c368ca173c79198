// CALA force per unit radial length; derivation in docs/structure.md.
#include "cosim/structure/cala_loads.hpp"

#include <algorithm>
#include <cmath>

namespace cosim::structure {

namespace {

// sin and cos of the half-gore angle pi/N, the same for every station of a
// canopy: computed once per gore count (per thread), not at every call of
// every right-hand side.
struct HalfGore {
  int gores = 0;
  double sin_h = 0.0, cos_h = 1.0;
};

const HalfGore& half_gore(int gores) {
  thread_local HalfGore cached;
  if (cached.gores != gores) {
    const double half_gore_angle = 3.14159265358979323846 / gores;
    cached = HalfGore{gores, std::sin(half_gore_angle), std::cos(half_gore_angle)};
  }
  return cached;
}

}  // namespace

CalaLoad cala_load_per_length(double dp, double radius, double gore_width, double nx, double ny, int gores,
                              double hoop_stiffness, double psi_guess) {
  const HalfGore& h = half_gore(gores);
  const double sin_h = h.sin_h, cos_h = h.cos_h;
  const double chord = 2.0 * std::max(radius, 0.0) * sin_h;  // c = 2 R sin(pi/N)
  CalaLoad out;
  out.bulge = solve_bulge_angle(gore_width, chord, dp, hoop_stiffness, psi_guess);
  // Pressure resultant of the two half-gores, each dp c/2 along its mid-gore
  // normal (sin phi e_r(+-pi/N) + cos phi e_y); their sum lies in the meridian.
  out.fr = dp * chord * cos_h * nx;
  out.fy = dp * chord * ny;
  // Hoop pull of the two horizontal members' chord-wise tension components.
  out.fr -= 2.0 * out.bulge.tension * std::cos(out.bulge.psi) * sin_h;
  return out;
}

}  // namespace cosim::structure
