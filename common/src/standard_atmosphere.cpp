// The lower U.S. Standard Atmosphere 1976, see standard_atmosphere.hpp.
#include "cosim/common/standard_atmosphere.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cosim::us1976 {
namespace {

// The standard's defining constants.
constexpr double g0 = 9.80665;        // [m^2/(s^2 m')], one geopotential metre per metre at sea level
constexpr double r0 = 6356766.0;      // effective Earth radius for the geopotential [m]
constexpr double R_star = 8.31432e3;  // gas constant [N m/(kmol K)]
constexpr double M0 = 28.9644;        // sea-level mean molecular weight [kg/kmol]
constexpr double T0 = 288.15;         // sea-level temperature [K]
constexpr double P0 = 101325.0;       // sea-level pressure [Pa]
constexpr double beta = 1.458e-6;     // Sutherland's constant [kg/(s m K^1/2)]
constexpr double S = 110.4;           // Sutherland's temperature [K]

// The layers: base geopotential altitude H_b [m'] and molecular-scale
// temperature gradient L_b [K/m'] (the standard's Table 4). The first extends
// down to -5 km; the last ends at 84852 m' (86 km geometric).
struct Layer {
  double base, lapse;
};
constexpr std::array<Layer, 7> layers{{{0.0, -6.5e-3},
                                       {11000.0, 0.0},
                                       {20000.0, 1.0e-3},
                                       {32000.0, 2.8e-3},
                                       {47000.0, 0.0},
                                       {51000.0, -2.8e-3},
                                       {71000.0, -2.0e-3}}};

// Molecular-scale temperature TM and pressure P at H, going up layer by layer
// from sea level with the hydrostatic equation: eq. 33a, P = P_b (T_b / T)^(g0 M0 / (R* L_b)),
// where the layer has a gradient, and eq. 33b, P = P_b exp(-g0 M0 (H - H_b) / (R* T_b)),
// where it is isothermal.
void temperature_and_pressure(double H, double& TM, double& P) {
  double Tb = T0, Pb = P0;
  std::size_t b = 0;
  // Base values of the layer holding H (the first layer for H < 0).
  while (b + 1 < layers.size() && H >= layers[b + 1].base) {
    const double dH = layers[b + 1].base - layers[b].base;
    const double Tt = Tb + layers[b].lapse * dH;
    Pb = layers[b].lapse == 0.0 ? Pb * std::exp(-g0 * M0 * dH / (R_star * Tb))
                                : Pb * std::pow(Tb / Tt, g0 * M0 / (R_star * layers[b].lapse));
    Tb = Tt;
    ++b;
  }
  const double dH = H - layers[b].base, L = layers[b].lapse;
  TM = Tb + L * dH;
  P = L == 0.0 ? Pb * std::exp(-g0 * M0 * dH / (R_star * Tb)) : Pb * std::pow(Tb / TM, g0 * M0 / (R_star * L));
}

// M/M0 from 80 to 86 km geometric altitude in steps of 0.5 km (the standard's
// Table 8), linearly interpolated; 1 below 80 km. The kinetic temperature is
// T = TM M/M0; the density needs TM only.
double molecular_weight_ratio(double z) {
  constexpr std::array<double, 13> ratio{1.000000, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870,
                                         0.999829, 0.999786, 0.999741, 0.999694, 0.999641, 0.999579};
  if (z <= 80000.0) return 1.0;
  const double s = (z - 80000.0) / 500.0;
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(s), ratio.size() - 2);
  const double w = s - static_cast<double>(k);
  return (1.0 - w) * ratio[k] + w * ratio[k + 1];
}

}  // namespace

double geopotential_altitude(double z) { return r0 * z / (r0 + z); }

Air at_altitude(double z) {
  if (!(z >= min_altitude_m && z <= max_altitude_m)) {
    std::ostringstream what;
    what << "altitude " << z << " m is outside the U.S. Standard Atmosphere 1976 range [" << min_altitude_m << ", "
         << max_altitude_m << "] m";
    throw std::out_of_range(what.str());
  }
  double TM = 0.0, P = 0.0;
  temperature_and_pressure(geopotential_altitude(z), TM, P);
  const double T = TM * molecular_weight_ratio(z);
  const double rho = P * M0 / (R_star * TM);            // ideal gas, molecular-scale temperature
  const double mu = beta * std::pow(T, 1.5) / (T + S);  // Sutherland
  Air a = Air::from_dynamic(rho, mu);
  a.altitude = z;
  a.temperature = T;
  a.pressure = P;
  return a;
}

}  // namespace cosim::us1976
