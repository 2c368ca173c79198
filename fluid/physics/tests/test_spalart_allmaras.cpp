// The Spalart–Allmaras closure against its defining properties: the log
// layer is an exact equilibrium of production, destruction and diffusion
// (Spalart & Allmaras 1994, the calibration of c_w1), f_w(1) = 1, the
// published constants, and the S~ limiter's positivity and continuity.
#include "cosim/physics/spalart_allmaras.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cosim::physics {
namespace {

TEST(SpalartAllmaras, ConstantsAreThePublishedOnes) {
  SpalartAllmaras sa;
  EXPECT_NEAR(sa.constants().c_w1(), 3.239067817, 1e-9);
  EXPECT_DOUBLE_EQ(sa.f_v1(7.1), 0.5);  // chi = c_v1
  EXPECT_DOUBLE_EQ(sa.f_w(1.0), 1.0);
  // r at its cap of 10: g is large and f_w is (1 + c_w3^6)^(1/6).
  EXPECT_NEAR(sa.f_w(10.0), std::pow(65.0, 1.0 / 6.0), 1e-6);
}

TEST(SpalartAllmaras, EddyViscosityTendsToNuTildeAwayFromWalls) {
  SpalartAllmaras sa;
  const double nu = 1.5e-5;
  EXPECT_EQ(sa.eddy_viscosity(0.0, nu), 0.0);
  EXPECT_NEAR(sa.eddy_viscosity(1e3 * nu, nu) / (1e3 * nu), 1.0, 1e-6);
  EXPECT_NEAR(sa.eddy_viscosity(7.1 * nu, nu), 0.5 * 7.1 * nu, 1e-18);
}

// In the log layer, nu~ = kappa u_tau y and S~ = u_tau / (kappa y): then r = 1,
// f_w = 1, and c_b1 u_tau^2 - c_w1 kappa^2 u_tau^2 + (1 + c_b2) kappa^2 u_tau^2 / sigma = 0,
// the diffusion of nu~ (d/dy(nu~ dnu~/dy) + c_b2 (dnu~/dy)^2) / sigma balancing the rest.
TEST(SpalartAllmaras, LogLayerIsAnExactEquilibrium) {
  SpalartAllmaras sa;
  const SpalartAllmarasConstants& c = sa.constants();
  const double nu = 1.5e-5, u_tau = 0.3;
  for (double y : {1e-3, 1e-2, 0.1}) {
    const double nu_t = c.kappa * u_tau * y;
    const double s_target = u_tau / (c.kappa * y);
    // Omega such that S~ = Omega + nu~ f_v2 / (kappa y)^2 is the log layer's.
    const double omega = s_target - nu_t * sa.f_v2(nu_t / nu) / (c.kappa * c.kappa * y * y);
    const SaSourceTerms s = sa.source_terms(nu_t, nu, omega, y);
    EXPECT_NEAR(s.modified_vorticity, s_target, 1e-12 * s_target);
    EXPECT_NEAR(s.f_w, 1.0, 1e-12);
    const double diffusion = (1.0 + c.c_b2) * c.kappa * c.kappa * u_tau * u_tau / c.sigma;
    const double balance = s.production - s.destruction_rate * nu_t + diffusion;
    EXPECT_NEAR(balance, 0.0, 1e-12 * diffusion) << "y = " << y;
  }
}

// Where f_v2 < 0 (chi of order 1 to 10) S~ would fall toward or below zero; the
// limited S~ stays in [0.1, 0.3] Omega there and meets the plain one at
// Sbar = -c_v2 Omega.
TEST(SpalartAllmaras, LimitedModifiedVorticityStaysPositive) {
  SpalartAllmaras sa;
  const double nu = 1.5e-5, omega = 2.0;
  for (double chi = 0.5; chi < 50; chi *= 1.3)
    for (double d : {1e-4, 1e-3, 1e-2}) {
      const SaSourceTerms s = sa.source_terms(chi * nu, nu, omega, d);
      EXPECT_GT(s.modified_vorticity, 0.1 * omega) << "chi " << chi << ", d " << d;
      EXPECT_GE(s.production, 0.0);
      EXPECT_GE(s.destruction_rate, 0.0);
    }
  // At the switch, nu~ f_v2 / (kappa d)^2 = -c_v2 Omega: both forms give (1 - c_v2) Omega.
  const SpalartAllmarasConstants& c = sa.constants();
  const double chi = 5.0, nu_t = chi * nu, f_v2 = sa.f_v2(chi);
  ASSERT_LT(f_v2, 0.0);
  const double d = std::sqrt(nu_t * f_v2 / (-c.c_v2 * omega)) / c.kappa;
  EXPECT_NEAR(sa.source_terms(nu_t, nu, omega, d * (1 + 1e-9)).modified_vorticity, (1 - c.c_v2) * omega, 1e-7);
  EXPECT_NEAR(sa.source_terms(nu_t, nu, omega, d * (1 - 1e-9)).modified_vorticity, (1 - c.c_v2) * omega, 1e-7);
}

TEST(SpalartAllmaras, NoVorticityGivesNoProductionAndCappedDestruction) {
  SpalartAllmaras sa;
  const double nu = 1.5e-5, nu_t = 1e-3, d = 0.5;
  const SaSourceTerms s = sa.source_terms(nu_t, nu, 0.0, d);
  // S~ = nu~ f_v2 / (kappa d)^2 > 0 at large chi; r = nu~ / (S~ kappa^2 d^2) = 1 / f_v2, capped at 10.
  const double f_v2 = sa.f_v2(nu_t / nu);
  EXPECT_NEAR(s.modified_vorticity, nu_t * f_v2 / (0.41 * 0.41 * d * d), 1e-15);
  EXPECT_NEAR(s.f_w, sa.f_w(std::min(1.0 / f_v2, 10.0)), 1e-12);
  EXPECT_NEAR(s.destruction_rate, sa.constants().c_w1() * s.f_w * nu_t / (d * d), 1e-15);
}

}  // namespace
}  // namespace cosim::physics
