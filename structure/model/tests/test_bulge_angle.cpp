// The bulge-angle solver against closed-form points: choose psi, build the
// inputs that have it as root, and recover it.
#include "cosim/structure/bulge_angle.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cosim::structure;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kEh = 3.0e4;  // fabric hoop stiffness [N/m]

// dp that makes psi the root for chord c and width w: kappa = psi - (w/c) sin psi.
double pressure_for(double psi, double w, double c) {
  const double kappa = (c - w) / c * psi + (w / c) * psi_minus_sin(psi);
  return 2.0 * kEh * kappa / w;
}
}  // namespace

TEST(BulgeAngle, PsiMinusSinIsAccurateForSmallAngles) {
  for (double psi : {1e-8, 1e-4, 0.01, 0.0999, 0.1001, 0.4999, 0.5001, 1.0, 3.0}) {
    // Reference in long double: the alternating series (30 terms) below 1, the
    // direct difference above (where it loses nothing at long double precision).
    long double exact = 0.0L;
    const long double p = psi;
    if (psi < 1.0) {
      long double term = p * p * p / 6.0L;
      for (int k = 0; k < 30; ++k) {
        exact += term;
        term *= -p * p / ((2 * k + 4) * (2 * k + 5));
      }
    } else {
      exact = p - std::sin(p);
    }
    EXPECT_NEAR(psi_minus_sin(psi) / static_cast<double>(exact), 1.0, 1e-14) << psi;
  }
}

TEST(BulgeAngle, InextensibleClosedFormPoints) {
  // No pressure, slack gore: psi / sin psi = w / c.
  for (double psi : {1e-3, 0.1, kPi / 6, kPi / 4, kPi / 2, 2 * kPi / 3, 3.0, kPi - 1e-6}) {
    const double c = 0.2, w = c * psi / std::sin(psi);
    const BulgeSolution s = solve_bulge_angle(w, c, 0.0, kEh);
    // Conditioning: dpsi = d(w/c) / g'(psi); w/c is known to ~1e-16 relative.
    const double tol = 1e-15 * (w / c) / (1.0 - (w / c) * std::cos(psi)) + 1e-15;
    EXPECT_NEAR(s.psi, psi, 10 * tol) << "psi " << psi;
    EXPECT_EQ(s.tension, 0.0);
    EXPECT_LT(s.iterations, 40);
  }
}

TEST(BulgeAngle, PressurisedClosedFormPoints) {
  // Slack (w > c), taut (w = c) and stretched (w < c) gores under pressure.
  for (double ratio : {1.3, 1.0, 0.999}) {
    for (double psi : {1e-6, 1e-4, 0.01, 0.3, 1.2, 2.5, 3.1}) {
      const double c = 0.15, w = ratio * c;
      const double dp = pressure_for(psi, w, c);
      if (!(dp > 0.0)) continue;  // psi below the slack gore's own angle: not a root with dp > 0
      if (dp * w / (2 * kEh) > kMaxHoopStrainParameter) continue;  // beyond the clamp (fabric strain > ~100 %)
      const BulgeSolution s = solve_bulge_angle(w, c, dp, kEh);
      EXPECT_NEAR(s.psi / psi, 1.0, 1e-11) << "w/c " << ratio << " psi " << psi;
      // Tension: equilibrium dp r_b, and the elastic law E_h (arc / w - 1).
      const double T = dp * c / (2.0 * std::sin(psi));
      EXPECT_NEAR(s.tension / T, 1.0, 1e-10);
      const double strain = (c * psi / std::sin(psi) - w) / w;
      EXPECT_NEAR(s.tension, kEh * strain, 1e-8 * kEh * std::abs(strain) + 1e-9);
      // Negative pressure (gore pushed in): the same arc, bulging the other way.
      const BulgeSolution n = solve_bulge_angle(w, c, -dp, kEh);
      EXPECT_EQ(n.psi, s.psi);
      EXPECT_EQ(n.tension, s.tension);
    }
  }
}

TEST(BulgeAngle, TautLimitIsBoundedAndContinuous) {
  // Taut gore: psi^3 / 6 ~ kappa, T ~ dp c / (2 psi): finite for any dp.
  const double c = 0.1, w = 0.1;
  const double dp = 50.0;
  const BulgeSolution s = solve_bulge_angle(w, c, dp, kEh);
  const double kappa = dp * w / (2 * kEh);
  EXPECT_NEAR(s.psi / std::cbrt(6 * kappa), 1.0, 1e-3);
  EXPECT_TRUE(std::isfinite(s.tension));
  // dp -> 0 on a stretched gore tends to the unpressurised elastic tension.
  const double w2 = 0.098;
  const BulgeSolution a = solve_bulge_angle(w2, c, 1e-9, kEh), b = solve_bulge_angle(w2, c, 0.0, kEh);
  EXPECT_EQ(b.psi, 0.0);
  EXPECT_NEAR(b.tension, kEh * (c - w2) / w2, 1e-9);
  EXPECT_NEAR(a.tension / b.tension, 1.0, 1e-8);
  // c -> 0 (radial at the axis) tends to the closed loop psi = pi.
  const BulgeSolution z = solve_bulge_angle(0.05, 0.0, dp, kEh), e = solve_bulge_angle(0.05, 1e-9, dp, kEh);
  EXPECT_EQ(z.psi, kPi);
  EXPECT_NEAR(e.psi, kPi, 1e-6);
  EXPECT_NEAR(e.tension / z.tension, 1.0, 1e-6);
}

TEST(BulgeAngle, NeverNaNNorUnbounded) {
  int cases = 0;
  for (double w : {1e-6, 0.01, 0.2, 0.5})
    for (double c : {-0.1, 0.0, 1e-12, 1e-6, 0.0099, 0.01, 0.0101, 0.2, 0.5, 2.0})
      for (double dp : {-1e4, -20.0, -1e-12, 0.0, 1e-12, 20.0, 1e4, 1e9})
        for (double guess : {-1.0, 1e-9, 1.0, 3.1}) {
          const BulgeSolution s = solve_bulge_angle(w, c, dp, kEh, guess);
          ASSERT_TRUE(std::isfinite(s.psi) && std::isfinite(s.tension)) << w << " " << c << " " << dp;
          ASSERT_GE(s.psi, 0.0);
          ASSERT_LE(s.psi, kPi);
          ASSERT_GE(s.tension, 0.0);
          // Bounded: the tension is what the fabric carries at the arc's strain.
          const double kappa = std::abs(dp) * w / (2 * kEh);
          // (Only where sin(psi) is well conditioned: near pi the double psi
          // carries 4e-16 / (pi - psi) relative error into sin(psi).)
          if (c > 0.0 && dp != 0.0 && kappa < kMaxHoopStrainParameter && s.psi > 0.0 && kPi - s.psi > 1e-6) {
            const double strain = (c * s.psi / std::sin(s.psi) - w) / w;
            ASSERT_NEAR(s.tension, kEh * strain, 1e-5 * kEh * std::abs(strain) + 1e-9 * kEh)
                << w << " " << c << " " << dp;
          }
          ASSERT_LT(s.iterations, 60);
          ++cases;
        }
  EXPECT_EQ(cases, 4 * 10 * 8 * 4);
}

TEST(BulgeAngle, ReturnsTheSineAndCosineOfItsRoot) {
  // The solver carries sin and cos of its iterates (series at small angles,
  // angle addition after short steps): they must be those of the root it
  // returns, to rounding, from any start and at every scale of psi.
  double worst_sin = 0, worst_cos = 0;
  int cases = 0;
  for (double ratio : {1.3, 1.0, 0.999})
    for (double psi : {1e-6, 1e-3, 0.1, 0.2499, 0.2501, 0.7, 1.5, 2.5, 3.1})
      for (double guess : {-1.0, 0.9 * psi, psi * (1 + 1e-7), std::min(3.0, 1.5 * psi)}) {
        const double c = 0.15, w = ratio * c, dp = pressure_for(psi, w, c);
        if (!(dp > 0.0) || dp * w / (2 * kEh) > kMaxHoopStrainParameter) continue;
        const BulgeSolution s = solve_bulge_angle(w, c, dp, kEh, guess);
        worst_sin = std::max(worst_sin, std::abs(s.sin_psi / std::sin(s.psi) - 1.0));
        worst_cos = std::max(worst_cos, std::abs(s.cos_psi - std::cos(s.psi)));
        ++cases;
      }
  EXPECT_EQ(cases, 60);  // the slack gore has no root with dp > 0 below its own angle
  EXPECT_LT(worst_sin, 2e-15);
  EXPECT_LT(worst_cos, 1e-15);
  const BulgeSolution axis = solve_bulge_angle(0.2, 0.0, 10.0, kEh);  // the closed loop at the axis
  EXPECT_EQ(axis.sin_psi, 0.0);
  EXPECT_EQ(axis.cos_psi, -1.0);
}
