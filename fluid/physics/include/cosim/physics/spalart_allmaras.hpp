// The Spalart–Allmaras one-equation turbulence model, the closure every
// fluid of the project shares (docs/fluid.md, "Turbulence"): the working
// variable nu~ [m^2/s] obeys
//
//   D nu~/Dt = c_b1 S~ nu~ - c_w1 f_w (nu~/d)^2
//              + (1/sigma) [ div((nu + nu~) grad nu~) + c_b2 |grad nu~|^2 ],
//
// with the eddy viscosity nu_t = nu~ f_v1(chi), chi = nu~/nu, and
//   f_v1 = chi^3 / (chi^3 + c_v1^3),   f_v2 = 1 - chi / (1 + chi f_v1),
//   S~   = Omega + nu~ f_v2 / (kappa d)^2           (Omega the vorticity magnitude),
//   r    = min(nu~ / (S~ (kappa d)^2), 10),  g = r + c_w2 (r^6 - r),
//   f_w  = g ((1 + c_w3^6) / (g^6 + c_w3^6))^(1/6),
// d the distance to the nearest wall (sheet_distance.hpp). This is the
// fully turbulent form without the trip term (f_t2 = 0), "SA-noft2" in
// Allmaras, Johnson & Spalart, "Modifications and Clarifications for the
// Implementation of the Spalart-Allmaras Turbulence Model", ICCFD7-1902,
// 2012, with that paper's limiter that keeps S~ from falling below 0.3 Omega
// (its Eq. 11) where f_v2 < 0 would make it small or negative.
//
// Here only the closure: the terms a discretisation needs at one point. The
// transport (convection, diffusion, the implicit step) belongs to each solver.
#pragma once

namespace cosim::physics {

struct SpalartAllmarasConstants {
  double c_b1 = 0.1355, c_b2 = 0.622, sigma = 2.0 / 3.0, kappa = 0.41;
  double c_w2 = 0.3, c_w3 = 2.0, c_v1 = 7.1;
  double c_v2 = 0.7, c_v3 = 0.9;  // the S~ limiter (ICCFD7-1902, Eq. 11)
  double c_w1() const { return c_b1 / (kappa * kappa) + (1.0 + c_b2) / sigma; }
};

// The point terms of the nu~ equation, split so that an implicit step keeps
// nu~ >= 0: production P >= 0 is explicit, destruction is
// destruction_rate * nu~ with destruction_rate >= 0 taken implicitly.
struct SaSourceTerms {
  double production = 0.0;          // c_b1 S~ nu~ [m^2/s^2]
  double destruction_rate = 0.0;    // c_w1 f_w nu~ / d^2 [1/s]: destruction = destruction_rate * nu~
  double modified_vorticity = 0.0;  // S~ [1/s]
  double f_w = 0.0;
};

class SpalartAllmaras {
 public:
  explicit SpalartAllmaras(SpalartAllmarasConstants c = {}) : c_(c), c_w1_(c.c_w1()) {}
  const SpalartAllmarasConstants& constants() const { return c_; }

  double f_v1(double chi) const;
  double f_v2(double chi) const;
  double f_w(double r) const;
  // nu_t = nu~ f_v1(nu~/nu) [m^2/s]; nu~ >= 0, nu > 0.
  double eddy_viscosity(double nu_tilde, double nu) const;
  // The source terms at nu~ >= 0, molecular nu > 0, vorticity magnitude
  // Omega >= 0 [1/s] and wall distance d > 0 [m].
  SaSourceTerms source_terms(double nu_tilde, double nu, double vorticity, double distance) const;

 private:
  SpalartAllmarasConstants c_;
  double c_w1_;
};

}  // namespace cosim::physics
