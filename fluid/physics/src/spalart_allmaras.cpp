// The Spalart–Allmaras closure, see spalart_allmaras.hpp.
#include "cosim/physics/spalart_allmaras.hpp"

#include <algorithm>
#include <cmath>

namespace cosim::physics {

double SpalartAllmaras::f_v1(double chi) const {
  const double chi3 = chi * chi * chi, cv13 = c_.c_v1 * c_.c_v1 * c_.c_v1;
  return chi3 / (chi3 + cv13);
}

double SpalartAllmaras::f_v2(double chi) const { return 1.0 - chi / (1.0 + chi * f_v1(chi)); }

namespace {
double sixth_power(double x) {
  const double x3 = x * x * x;
  return x3 * x3;
}
}  // namespace

double SpalartAllmaras::f_w(double r) const {
  const double g = r + c_.c_w2 * (sixth_power(r) - r);
  const double cw36 = sixth_power(c_.c_w3);
  // The sixth root as the square root of the cube root.
  return g * std::sqrt(std::cbrt((1.0 + cw36) / (sixth_power(g) + cw36)));
}

double SpalartAllmaras::eddy_viscosity(double nu_tilde, double nu) const { return nu_tilde * f_v1(nu_tilde / nu); }

SaSourceTerms SpalartAllmaras::source_terms(double nu_tilde, double nu, double vorticity, double d) const {
  SaSourceTerms s;
  const double chi = nu_tilde / nu, kd2 = c_.kappa * c_.kappa * d * d;
  // S~ = Omega + Sbar, with Sbar = nu~ f_v2 / (kappa d)^2; where Sbar < -c_v2 Omega
  // the limited form keeps S~ >= 0.3 Omega (ICCFD7-1902, Eq. 11).
  const double s_bar = nu_tilde * f_v2(chi) / kd2;
  if (s_bar >= -c_.c_v2 * vorticity) s.modified_vorticity = vorticity + s_bar;
  else
    s.modified_vorticity = vorticity + vorticity * (c_.c_v2 * c_.c_v2 * vorticity + c_.c_v3 * s_bar) /
                                           ((c_.c_v3 - 2.0 * c_.c_v2) * vorticity - s_bar);
  s.production = c_.c_b1 * s.modified_vorticity * nu_tilde;
  // r = nu~ / (S~ kappa^2 d^2), capped at 10 (f_w is then flat); S~ = 0 gives the cap.
  const double r = s.modified_vorticity > 0 ? std::min(nu_tilde / (s.modified_vorticity * kd2), 10.0) : 10.0;
  s.f_w = f_w(r);
  s.destruction_rate = c_w1_ * s.f_w * nu_tilde / (d * d);
  return s;
}

}  // namespace cosim::physics
