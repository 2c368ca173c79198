// CALA loads: the 2-D formula against the 3-D resultant of the two half-gores'
// horizontal members, and the axial resultant of uniform dp on whole shapes
// against dp N R_s^2 sin(pi/N).
#include "cosim/structure/cala_loads.hpp"
#include "cosim/structure/initial_shape.hpp"
#include "cosim/structure/msd_model.hpp"

#include "c9_test_parameters.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace cosim::structure;

namespace {
constexpr double kPi = 3.14159265358979323846;
using V3 = std::array<double, 3>;  // (radial at azimuth 0, azimuthal, axial)
V3 operator+(V3 a, V3 b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 operator*(double s, V3 a) { return {s * a[0], s * a[1], s * a[2]}; }
V3 e_r(double th) { return {std::cos(th), std::sin(th), 0.0}; }
V3 e_th(double th) { return {-std::sin(th), std::cos(th), 0.0}; }
}  // namespace

TEST(CalaLoads, EqualsThreeDimensionalHalfGoreResultant) {
  const int N = 28;
  const double h = kPi / N, Eh = 3e4;
  for (double phi : {0.0, 0.4, 1.2, kPi / 2, 2.0, -0.5})
    for (double dp : {30.0, -12.0, 0.0})
      for (double wc : {1.4, 1.02, 0.995}) {
        const double R = 0.9, c = 2 * R * std::sin(h), w = wc * c;
        const CalaLoad L = cala_load_per_length(dp, R, w, std::sin(phi), std::cos(phi), N, Eh);
        const double psi = L.bulge.psi, T = L.bulge.tension;
        // Radial 0 sees, from the gore on either side (+-), the arc tension T along
        // the arc's end tangent: cos(psi) along the chord (towards the other
        // radial) + sin(psi) along the bulge direction, the mid-gore normal
        // b = sin(phi) e_r(+-pi/N) + cos(phi) e_y (sign of dp: outward or inward).
        const double sgn = dp > 0 ? 1.0 : (dp < 0 ? -1.0 : 0.0);
        V3 total{0, 0, 0};
        for (double side : {+1.0, -1.0}) {
          const V3 chord = side * e_th(side * h);  // unit, from radial 0 to its neighbour
          const V3 bulge = std::sin(phi) * e_r(side * h) + V3{0, 0, std::cos(phi)};
          total = total + T * std::cos(psi) * chord + T * std::sin(psi) * sgn * bulge;
        }
        EXPECT_NEAR(total[1], 0.0, 1e-12);  // no azimuthal force: the meridian is a symmetry plane
        EXPECT_NEAR(L.fr, total[0], 1e-9 * (std::abs(total[0]) + 1.0)) << phi << " " << dp << " " << wc;
        EXPECT_NEAR(L.fy, total[2], 1e-9 * (std::abs(total[2]) + 1.0)) << phi << " " << dp << " " << wc;
        // The form: dp c (cos(pi/N) sin phi, cos phi) + hoop pull toward the axis.
        EXPECT_NEAR(L.fy, dp * c * std::cos(phi), 1e-9);
        EXPECT_NEAR(L.fr, dp * c * std::cos(h) * std::sin(phi) - 2 * T * std::cos(psi) * std::sin(h), 1e-9);
        if (dp != 0.0 && wc > 1.0) {  // slack gore: T = dp r_b with r_b = c / (2 sin psi)
          EXPECT_NEAR(T, std::abs(dp) * c / (2 * std::sin(psi)), 1e-9 * T);
        }
      }
}

TEST(CalaLoads, HoopPullIsMeridionalTowardApexInFlatRegion) {
  // Flat region (phi = 0, normal up): the hoop pull is along -tangent, i.e. a
  // meridional force toward the apex; the pressure force is normal, dp c.
  const int N = 28;
  const double R = 0.5, c = 2 * R * std::sin(kPi / N);
  const CalaLoad L = cala_load_per_length(10.0, R, 1.1 * c, 0.0, 1.0, N, 3e4);
  EXPECT_NEAR(L.fy, 10.0 * c, 1e-12);
  EXPECT_LT(L.fr, 0.0);
  EXPECT_NEAR(L.fr, -2 * L.bulge.tension * std::cos(L.bulge.psi) * std::sin(kPi / N), 1e-12);
}

namespace {
// Axial resultant over the whole canopy for uniform dp, relative to dp N R_s^2 sin(pi/N).
double axial_resultant_error(int canopy_nodes, double stiffness, bool wavy, double* psi_max = nullptr) {
  MsdParameters p = c9::c9_parameters();
  p.canopy_nodes = canopy_nodes;
  p.fabric_stiffness = stiffness;
  MsdModel model(p);
  ChainShape s = cone_cap_shape(p.canopy_radial_length(), canopy_nodes, p.line_length, p.line_nodes,
                                p.initial_shape.line_angle, p.initial_shape.cone_angle);
  if (wavy) {  // a smooth non-axisymmetric-looking distortion: an inverted apex and a stretched skirt
    for (int i = 1; i < canopy_nodes; ++i) {
      const double f = static_cast<double>(i) / (canopy_nodes - 1);
      s.y[i] += -0.3 * std::exp(-20 * f * f) + 0.05 * std::sin(7 * f);
      s.x[i] *= 1.0 + 0.15 * f * f;
    }
  }
  const double dp = 25.0;
  model.set_pressure(std::vector<double>(canopy_nodes, dp));
  const auto y = model.state_from_shape(s.x, s.y, s.payload_y);
  BulgeAngleWarmStart warm = model.cold_start();
  const MsdDiagnostics d = model.diagnose(y.data(), warm);
  const double Rs = s.x[canopy_nodes - 1];
  const double exact = dp * p.gores * Rs * Rs * std::sin(kPi / p.gores);
  if (psi_max) {
    *psi_max = 0;
    for (double v : d.psi) *psi_max = std::max(*psi_max, v);
  }
  return (d.pressure_axial_force - exact) / exact;
}
}  // namespace

TEST(CalaLoads, AxialResultantIsProjectedAreaWhateverPsi) {
  for (bool wavy : {false, true}) {
    double previous = 1.0;
    std::vector<double> errors;
    for (int n : {13, 25, 49, 97, 193}) {
      const double e = std::abs(axial_resultant_error(n, 3e4, wavy));
      errors.push_back(e);
      EXPECT_LT(e, previous) << "n = " << n;  // shrinks as nodes are added
      previous = e;
    }
    const double order = std::log(errors[errors.size() - 2] / errors.back()) / std::log(2.0);
    std::printf("%s shape: axial resultant relative error n=13: %.2e, n=193: %.2e, observed order %.2f\n",
                wavy ? "distorted" : "cone-cap", errors.front(), errors.back(), order);
    EXPECT_GT(order, 1.8);
    EXPECT_LT(errors.back(), 2e-4);
    // psi (here set by the fabric's hoop stiffness) changes only the hoop pull,
    // which is horizontal: the axial resultant is the same.
    double psi_soft = 0, psi_stiff = 0;
    const double soft = axial_resultant_error(25, 3e2, wavy, &psi_soft);
    const double stiff = axial_resultant_error(25, 3e6, wavy, &psi_stiff);
    EXPECT_GT(std::abs(psi_soft - psi_stiff), 1e-3);
    EXPECT_NEAR(soft, stiff, 1e-13);
  }
}
