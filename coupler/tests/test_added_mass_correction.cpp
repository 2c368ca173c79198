// The added-mass load correction of the explicit scheme against its closed
// form (docs/coupling.md): for a body of mass m whose fluid answers with the
// lagged pressure of an added mass M (dp_n = -(M/A) a_{n-1}) and a structure
// that carries the estimate M^ = mu A implicitly,
//     (m + M^) a_n = F + A dp'_n,   dp'_n = dp_n + mu a_{n-1}
//   => (m + M^) a_n = F + (M^ - M) a_{n-1}:
// the monolithic a = F / (m + M) at once for M^ = M, and an error that falls by
// (M^ - M) / (m + M^) each step for M^ > M.
#include "cosim/coupler/added_mass_correction.hpp"
#include "cosim/coupler/coupling_scheme.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cosim;

namespace {

// n nodes on the flat line y = 0 from x = 0 to 1, all moving with axial velocity v.
InterfaceState flat(std::size_t n, double v) {
  InterfaceState s;
  for (std::size_t i = 0; i < n; ++i) {
    s.x.push_back(static_cast<double>(i) / static_cast<double>(n - 1));
    s.y.push_back(0.0);
    s.u.push_back(0.0);
    s.v.push_back(v);
  }
  return s;
}

// The accelerations a_0 .. a_{steps-1} of the model above, with the loads
// corrected by AddedMassCorrection from the states it sees.
std::vector<double> accelerations(double m, double M, double M_hat, double F, int steps) {
  const double area = 2.0, dt = 0.01;
  AddedMassSettings settings;
  settings.enabled = true;
  settings.mass_per_area = M_hat / area;
  AddedMassCorrection correction(settings, 5);
  InterfaceState state = flat(5, 0.0);
  double a_before = 0.0;
  std::vector<double> out;
  for (int k = 0; k < steps; ++k) {
    std::vector<double> dp(5, -(M / area) * a_before);  // the fluid's lagged answer
    InterfaceLoads loads = correction.window_loads(InterfaceLoads{dp});
    const double a = (F + area * loads.dp[2]) / (m + M_hat);
    InterfaceState next = flat(5, state.v[0] + a * dt);
    correction.window_closed(state, next, dt);
    state = next;
    a_before = a;
    out.push_back(a);
  }
  return out;
}

}  // namespace

TEST(AddedMassCorrection, NormalsOfAnArcAreRadial) {
  // Apex (0, R) to skirt along a circle: the left normal is the outward radius.
  InterfaceState s;
  const double R = 1.7;
  for (int i = 0; i <= 10; ++i) {
    double theta = i * 0.1;
    s.x.push_back(R * std::sin(theta));
    s.y.push_back(R * std::cos(theta));
  }
  std::vector<double> nx, ny;
  node_normals(s, nx, ny);
  for (int i = 1; i < 10; ++i) {
    EXPECT_NEAR(nx[i], s.x[i] / R, 1e-14);
    EXPECT_NEAR(ny[i], s.y[i] / R, 1e-14);
  }
  EXPECT_NEAR(std::hypot(nx[0], ny[0]), 1.0, 1e-15);
}

TEST(AddedMassCorrection, NormalAccelerationAlongTheNormal) {
  // The flat line's normal is +y: a = dv / dt; a radial velocity does not count.
  InterfaceState before = flat(4, 1.0), after = flat(4, 1.5);
  after.u.assign(4, 3.0);
  for (double a : normal_acceleration(before, after, 0.25)) EXPECT_NEAR(a, 2.0, 1e-15);
}

TEST(AddedMassCorrection, CorrectedLoadsAreDpPlusMuA) {
  AddedMassSettings settings;
  settings.enabled = true;
  settings.mass_per_area = 1.8;
  AddedMassCorrection correction(settings, 4);
  EXPECT_EQ(correction.window_loads({{1.0, 2.0, 3.0, 4.0}}).dp, (std::vector<double>{1.0, 2.0, 3.0, 4.0}));  // a = 0
  correction.window_closed(flat(4, 0.0), flat(4, -0.5), 0.1);                                                // a = -5
  for (double dp : correction.window_loads({{10.0, 10.0, 10.0, 10.0}}).dp) EXPECT_NEAR(dp, 10.0 - 9.0, 1e-12);
}

// Without coupling.added_mass the explicit scheme has no load part: the
// structure gets the fluid's loads as they are, whatever the interface did.
TEST(AddedMassCorrection, ExplicitSchemeWithoutItHandsOnTheLoads) {
  EXPECT_EQ(make_added_mass_correction(AddedMassSettings{}, 4), nullptr);
  std::unique_ptr<StructureScheme> scheme = make_explicit_structure_scheme(AddedMassSettings{}, 4);
  scheme->window_closed(flat(4, 0.0), flat(4, -0.5), 0.1);
  EXPECT_EQ(scheme->window_loads({{1.0, 2.0, 3.0, 4.0}}).dp, (std::vector<double>{1.0, 2.0, 3.0, 4.0}));
}

// With it, the scheme's loads are the correction's: dp + mu a of the last closed window.
TEST(AddedMassCorrection, ExplicitSchemeWithItCorrectsTheLoads) {
  AddedMassSettings settings;
  settings.enabled = true;
  settings.mass_per_area = 1.8;
  std::unique_ptr<StructureScheme> scheme = make_explicit_structure_scheme(settings, 4);
  scheme->window_closed(flat(4, 0.0), flat(4, -0.5), 0.1);  // a = -5
  for (double dp : scheme->window_loads({{10.0, 10.0, 10.0, 10.0}}).dp) EXPECT_NEAR(dp, 10.0 - 9.0, 1e-12);
}

TEST(AddedMassCorrection, ExactEstimateGivesTheMonolithicAcceleration) {
  const double m = 1.0, F = -9.81;
  for (double ratio : {10.0, 100.0}) {
    const double M = ratio * m;
    for (double a : accelerations(m, M, M, F, 30)) EXPECT_NEAR(a, F / (m + M), 1e-12 * std::abs(F / (m + M)));
  }
}

TEST(AddedMassCorrection, OverestimateDampsTheLagByItsClosedFormFactor) {
  const double m = 1.0, M = 100.0, M_hat = 2 * M, F = -9.81;
  const double exact = F / (m + M), factor = (M_hat - M) / (m + M_hat);  // 100 / 201
  std::vector<double> a = accelerations(m, M, M_hat, F, 12);
  for (std::size_t k = 1; k < a.size(); ++k) EXPECT_NEAR((a[k] - exact) / (a[k - 1] - exact), factor, 1e-6);
  EXPECT_LT(std::abs(a.back() - exact), 1e-3 * std::abs(exact));
}
