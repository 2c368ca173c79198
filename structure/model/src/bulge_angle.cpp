// Safeguarded Newton for the bulge angle; see bulge_angle.hpp for the equation.
#include "cosim/structure/bulge_angle.hpp"

#include <algorithm>
#include <cmath>

namespace cosim::structure {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxIterations = 60;
}  // namespace

namespace {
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
    out.psi = kPi;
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
  int it = 0;
  for (; it < kMaxIterations; ++it) {
    const double sin_psi = std::sin(psi), cos_psi = std::cos(psi);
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
    const double step = std::abs(next - psi);
    psi = next;
    if (step <= 1e-12 * psi) {  // quadratic convergence: the error is now ~(1e-12)^2 psi
      ++it;
      break;
    }
  }
  out.psi = psi;
  out.iterations = it;
  if (adp == 0.0) {
    out.tension = 0.0;  // slack gore
  } else if (psi <= 0.5 * kPi) {
    out.tension = adp * c / (2.0 * std::sin(psi));  // T = dp r_b, r_b = c / (2 sin psi)
  } else {
    // Same value, well conditioned near pi: at the root sin(psi) = (psi - kappa) c / w.
    out.tension = adp * w / (2.0 * (psi - kappa));
  }
  return out;
}

}  // namespace cosim::structure
