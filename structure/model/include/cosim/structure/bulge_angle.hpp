// The gore bulge angle psi of CALA's horizontal member (paper, MSD Model section).
//
// Across a gore, between two adjacent radials at the same station, the fabric
// (the "horizontal member") is a circular arc of half-angle psi over the chord
// c between the radials. Its constructed length is the gore width w. Inextensible
// fabric gives psi / sin(psi) = w / c; that has no solution with psi > 0 when
// w <= c (the taut gore), where the membrane tension dp * r_b = dp c / (2 sin psi)
// becomes unbounded. We regularise the taut limit with the fabric's hoop
// stiffness E_h [N/m]: the arc's length is w (1 + T / E_h), and its tension
// T [N/m] balances the pressure, T sin(psi) = |dp| c / 2. Eliminating T:
//
//     g(psi) = psi - (w / c) sin(psi) - kappa = 0,   kappa = |dp| w / (2 E_h),
//
// which has exactly one root in (0, pi) for kappa > 0; g is convex on [0, pi],
// so safeguarded Newton converges from any start. E_h -> infinity recovers the
// inextensible CALA relation. See docs/structure.md, "Taut limit".
#pragma once

namespace cosim::structure {

struct BulgeSolution {
  double psi = 0.0;      // bulge half-angle [rad], in [0, pi]
  double sin_psi = 0.0, cos_psi = 1.0;  // of psi, to rounding
  double tension = 0.0;  // horizontal-member tension per unit radial length [N/m], >= 0
  int iterations = 0;    // Newton iterations taken
};

// Largest kappa the solver accepts; beyond it the fabric would be strained by
// ~100 % and is clamped (documented; never reached by a physical load).
constexpr double kMaxHoopStrainParameter = 1.0;

// w: constructed gore width [m] (> 0); c: current chord between radials [m]
// (c <= 0 is a radial at or across the axis: the closed-loop limit psi = pi);
// dp: pressure difference [Pa]; hoop_stiffness: E_h [N/m] (> 0).
// psi_guess: a start value (e.g. the previous root); negative for none.
BulgeSolution solve_bulge_angle(double w, double c, double dp, double hoop_stiffness, double psi_guess = -1.0);

// psi - sin(psi), accurate also for small psi (no cancellation).
double psi_minus_sin(double psi);

}  // namespace cosim::structure
