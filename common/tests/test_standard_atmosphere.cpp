// The lower U.S. Standard Atmosphere 1976 against the standard's own tables:
// U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562, NASA-TM-X-74335), Table I
// (geometric altitude, SI units) and the layer-base values of its Table 4, each
// to the precision the table prints (half a unit of its last digit).
#include "cosim/common/standard_atmosphere.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace cosim;

namespace {

// |value - table| within half a unit of the table's last printed digit.
void expect_printed(double value, double table, double last_digit, const char* what, double z) {
  EXPECT_LE(std::abs(value - table), 0.5 * last_digit * (1 + 1e-9))
      << what << " at " << z << " m: " << value << ", table " << table;
}

struct Row {
  double z;                     // geometric altitude [m]
  double T, T_digit;            // temperature [K] and its last printed digit
  double P, P_digit;            // pressure [Pa]
  double rho, rho_digit;        // density [kg/m^3]
  double mu = 0, mu_digit = 0;  // dynamic viscosity [Pa s], when checked
};

}  // namespace

TEST(StandardAtmosphere, MatchesTableOne) {
  const Row rows[] = {
      {0.0, 288.15, 0.01, 1.01325e5, 1.0, 1.2250, 1e-4, 1.7894e-5, 1e-9},
      {3000.0, 268.66, 0.01, 7.0121e4, 1.0, 9.0925e-1, 1e-5, 1.6938e-5, 1e-9},
      {11000.0, 216.77, 0.01, 2.2700e4, 1.0, 3.6480e-1, 1e-5},
      {20000.0, 216.65, 0.01, 5.5293e3, 0.1, 8.8910e-2, 1e-6},
      {50000.0, 270.65, 0.01, 7.9779e1, 1e-3, 1.0269e-3, 1e-7},
      {80000.0, 198.64, 0.01, 1.0525, 1e-4, 1.8458e-5, 1e-9},
  };
  for (const Row& r : rows) {
    const Air a = us1976::at_altitude(r.z);
    ASSERT_TRUE(a.temperature && a.pressure && a.altitude);
    EXPECT_EQ(*a.altitude, r.z);
    expect_printed(*a.temperature, r.T, r.T_digit, "temperature", r.z);
    expect_printed(*a.pressure, r.P, r.P_digit, "pressure", r.z);
    expect_printed(a.density, r.rho, r.rho_digit, "density", r.z);
    if (r.mu > 0) expect_printed(a.dynamic_viscosity, r.mu, r.mu_digit, "viscosity", r.z);
    EXPECT_DOUBLE_EQ(a.kinematic_viscosity, a.dynamic_viscosity / a.density);
  }
}

// The sea-level kinematic viscosity of Table I, 1.4607e-5 m^2/s.
TEST(StandardAtmosphere, SeaLevelKinematicViscosity) {
  expect_printed(us1976::at_altitude(0).kinematic_viscosity, 1.4607e-5, 1e-9, "kinematic viscosity", 0);
}

// Table 4: the base of the third layer, H = 20 km' (z = 20.063 km geometric),
// P_b = 5474.9 Pa, and its density 0.088035 kg/m^3; exercises the
// geometric-to-geopotential conversion and the isothermal layer between 11 and 20 km'.
TEST(StandardAtmosphere, LayerBaseAtTwentyGeopotentialKilometres) {
  const double r0 = 6356766.0, H = 20000.0, z = r0 * H / (r0 - H);
  EXPECT_NEAR(us1976::geopotential_altitude(z), H, 1e-8);
  const Air a = us1976::at_altitude(z);
  expect_printed(*a.temperature, 216.65, 0.01, "temperature", z);
  expect_printed(*a.pressure, 5474.9, 0.1, "pressure", z);
  expect_printed(a.density, 0.088035, 1e-6, "density", z);
}

// The top, 86 km: the standard's kinetic temperature there is 186.87 K, below
// the molecular-scale 186.946 K by its M/M0 = 0.999579 (Table 8); the pressure
// 0.37338 Pa, the density 6.958e-6 kg/m^3.
TEST(StandardAtmosphere, TopOfTheLowerAtmosphere) {
  const Air a = us1976::at_altitude(86000.0);
  expect_printed(*a.temperature, 186.87, 0.01, "temperature", 86000);
  expect_printed(*a.pressure, 0.37338, 1e-5, "pressure", 86000);
  expect_printed(a.density, 6.958e-6, 1e-9, "density", 86000);
}

// Below sea level the first layer continues: Table I at -5 km, 320.68 K, 1.7776e5 Pa, 1.9311 kg/m^3.
TEST(StandardAtmosphere, BelowSeaLevel) {
  const Air a = us1976::at_altitude(-5000.0);
  expect_printed(*a.temperature, 320.68, 0.01, "temperature", -5000);
  expect_printed(*a.pressure, 1.7776e5, 10.0, "pressure", -5000);
  expect_printed(a.density, 1.9311, 1e-4, "density", -5000);
}

// Pressure is continuous across every layer boundary (the hydrostatic forms
// meet), and decreases monotonically with altitude.
TEST(StandardAtmosphere, PressureIsContinuousAndDecreasing) {
  const double r0 = 6356766.0;
  for (double H : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0}) {
    const double z = r0 * H / (r0 - H);
    const double below = *us1976::at_altitude(z - 1e-3).pressure, above = *us1976::at_altitude(z + 1e-3).pressure;
    EXPECT_GT(below, above) << H;
    EXPECT_NEAR(below, above, 1e-3 * below * 1e-3) << H;  // |dP/dz| / P < 1/(6 km)
  }
  double last = 1e300;
  for (double z = -5000.0; z <= 86000.0; z += 250.0) {
    const double p = *us1976::at_altitude(z).pressure;
    EXPECT_LT(p, last) << z;
    last = p;
  }
}

TEST(StandardAtmosphere, OutsideTheRangeIsAnError) {
  EXPECT_THROW(us1976::at_altitude(-5000.001), std::out_of_range);
  EXPECT_THROW(us1976::at_altitude(86000.001), std::out_of_range);
  EXPECT_THROW(us1976::at_altitude(std::nan("")), std::out_of_range);
  EXPECT_NO_THROW(us1976::at_altitude(us1976::min_altitude_m));
  EXPECT_NO_THROW(us1976::at_altitude(us1976::max_altitude_m));
}
