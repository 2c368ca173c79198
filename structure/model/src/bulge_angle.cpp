// Safeguarded Newton for the bulge angle; see bulge_angle.hpp for the equation.
#include "cosim/structure/bulge_angle.hpp"

#include <algorithm>
#include <cmath>

namespace cosim::structure {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxIterations = 60;
constexpr double kStepTolerance = 1e-8;  // the last Newton step, relative to psi
constexpr double kRotationStep = 1e-3;   // [rad] sin, cos updated by angle addition up to this step
constexpr double kRotationAngle = 0.25;  // [rad] ... and from this angle on

// psi - sin(psi), given sin(psi) (used above 0.5 only).
double psi_minus_sin(double psi, double sin_psi) {
  if (std::abs(psi) < 0.5) {
    // Taylor series psi^3/3! - psi^5/5! + ... - psi^17/17!: the first term left
    // out, psi^19/19!, is below 1e-17 of the sum for |psi| < 0.5. Above 0.5 the
    // direct difference loses less than 2.5e-15 relative.
    const double p2 = psi * psi;
    double sum = 0.0, term = psi * p2 / 6.0;
    for (int k = 0; k < 8; ++k) {
      sum += term;
      term *= -p2 / ((2 * k + 4) * (2 * k + 5));
    }
    return sum;
  }
  return psi - sin_psi;
}

// sin and cos for 0 <= psi <= kRotationAngle by their Taylor series to psi^13 and
// psi^14: the first terms left out are below 1e-20 of the sums; cheaper than
// the library's sincos.
void small_angle_sin_cos(double psi, double& sin_psi, double& cos_psi) {
  const double p2 = psi * psi;
  // Horner in psi^2 with the coefficients (-1)^k / (2k+1)! and (-1)^k / (2k)!.
  constexpr double sin_coeff[] = {1.0 / 6227020800.0, -1.0 / 39916800.0, 1.0 / 362880.0, -1.0 / 5040.0,
                                  1.0 / 120.0,        -1.0 / 6.0,        1.0};
  constexpr double cos_coeff[] = {-1.0 / 87178291200.0, 1.0 / 479001600.0, -1.0 / 3628800.0, 1.0 / 40320.0,
                                  -1.0 / 720.0,         1.0 / 24.0,        -0.5,             1.0};
  double s = sin_coeff[0], c = cos_coeff[0];
  for (int k = 1; k < 7; ++k) s = s * p2 + sin_coeff[k];
  for (int k = 1; k < 8; ++k) c = c * p2 + cos_coeff[k];
  sin_psi = psi * s;
  cos_psi = c;
}

// sin and cos of an iterate: the series at small angles, else the library.
void sin_cos(double psi, double& sin_psi, double& cos_psi) {
  if (psi <= kRotationAngle) small_angle_sin_cos(psi, sin_psi, cos_psi);
  else
    sin_psi = std::sin(psi), cos_psi = std::cos(psi);
}

// sin and cos of psi + delta from those of psi, for |delta| <= kRotationStep:
// angle addition with the series of sin(delta) and cos(delta) (the first
// term left out, delta^6 / 720, is below 2e-19).
void rotate_sin_cos(double delta, double& sin_psi, double& cos_psi) {
  const double d2 = delta * delta;
  const double cos_d = 1.0 - d2 * (0.5 - d2 / 24.0), sin_d = delta * (1.0 - d2 * (1.0 / 6.0 - d2 / 120.0));
  const double s = sin_psi * cos_d + cos_psi * sin_d;
  cos_psi = cos_psi * cos_d - sin_psi * sin_d;
  sin_psi = s;
}
}  // namespace

double psi_minus_sin(double psi) { return psi_minus_sin(psi, std::sin(psi)); }

BulgeSolution solve_bulge_angle(double w, double c, double dp, double hoop_stiffness, double psi_guess) {
  BulgeSolution out;
  const double adp = std::abs(dp);
  if (c <= 0.0) {
    // Radial at (or numerically across) the axis: the chord vanishes and the
    // gore is a closed loop, psi = pi. The tension is the c -> 0 limit of the
    // general solution below, |dp| w / (2 (pi - kappa)).
    const double kappa = std::min(adp * w / (2.0 * hoop_stiffness), kMaxHoopStrainParameter);
    out.psi = kPi, out.sin_psi = 0.0, out.cos_psi = -1.0;
    out.tension = adp * w / (2.0 * (kPi - kappa));
    return out;
  }
  if (adp == 0.0) {
    // No pressure: a slack gore (w > c) hangs at the inextensible angle with no
    // tension; a taut one (w <= c) is flat and stretched, T = E_h (c - w) / w.
    if (w <= c) {
      out.psi = 0.0;
      out.tension = hoop_stiffness * (c - w) / w;
      return out;
    }
  }
  const double rho = w / c;                  // ratio constructed width / chord
  const double one_minus_rho = (c - w) / c;  // exact for rho ~ 1
  const double kappa = std::min(adp * w / (2.0 * hoop_stiffness), kMaxHoopStrainParameter);

  // g(psi) = (1 - rho) psi + rho (psi - sin psi) - kappa, convex on [0, pi],
  // g(0) = -kappa <= 0 < g(pi) = pi - kappa. Newton from a point right of the
  // root decreases monotonically onto it; from the left, a step with g' > 0
  // overshoots to the right (convexity); g' <= 0 only left of the root, where we
  // restart from pi.
  // g and g' at each iterate from one sin and cos of it (one sincos call).
  auto g = [&](double p, double sin_p) { return one_minus_rho * p + rho * psi_minus_sin(p, sin_p) - kappa; };
  double psi;
  if (psi_guess > 0.0 && psi_guess < kPi) {
    psi = psi_guess;
  } else {
    // Small-angle estimate: (1 - rho) psi + rho psi^3 / 6 = kappa.
    const double a = std::max(-one_minus_rho, 0.0);
    psi = std::min(kPi, std::sqrt(6.0 * a / rho) + std::cbrt(6.0 * kappa / rho) + 1e-3);
  }
  if (adp == 0.0) psi = std::max(psi, std::sqrt(6.0 * (rho - 1.0) / rho));  // keep off the trivial root 0
  // sin and cos of each iterate: at the start, after a long step and at
  // small angles by sin_cos; after a short step to psi >= kRotationAngle by
  // rotate_sin_cos, whose error is absolute, a few 1e-17: relative to
  // sin(psi) within 1e-15 from kRotationAngle on (the tension divides by it).
  double sin_psi, cos_psi;
  sin_cos(psi, sin_psi, cos_psi);
  int it = 0;
  for (; it < kMaxIterations; ++it) {
    const double gv = g(psi, sin_psi);
    if (gv == 0.0) break;
    const double dg = 1.0 - rho * cos_psi;
    double next;
    if (dg <= 0.0) {
      next = kPi;  // left of g's minimum, hence left of the root
    } else {
      next = psi - gv / dg;
      if (next > kPi) next = kPi;
      if (next <= 0.0) next = 0.5 * psi;  // cannot happen from the right; kept as a guard
    }
    const double delta = next - psi;
    if (std::abs(delta) <= kRotationStep && next >= kRotationAngle) rotate_sin_cos(delta, sin_psi, cos_psi);
    else
      sin_cos(next, sin_psi, cos_psi);
    psi = next;
    // Quadratic convergence: the error left after a step delta is about
    // (g'' / 2 g') delta^2, below 1e-16 psi once |delta| <= 1e-8 psi.
    if (std::abs(delta) <= kStepTolerance * psi) {
      ++it;
      break;
    }
  }
  out.psi = psi;
  out.sin_psi = sin_psi, out.cos_psi = cos_psi;
  out.iterations = it;
  if (adp == 0.0) {
    out.tension = 0.0;  // slack gore
  } else if (psi <= 0.5 * kPi) {
    out.tension = adp * c / (2.0 * sin_psi);  // T = dp r_b, r_b = c / (2 sin psi)
  } else {
    // Same value, well conditioned near pi: at the root sin(psi) = (psi - kappa) c / w.
    out.tension = adp * w / (2.0 * (psi - kappa));
  }
  return out;
}

}  // namespace cosim::structure
