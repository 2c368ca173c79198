// A chain with a payload hanging from a fixed apex: static equilibrium (with
// damping) and energy conservation (without).
#include "cosim/structure/cvode_integrator.hpp"
#include "cosim/structure/initial_shape.hpp"
#include "cosim/structure/msd_model.hpp"

#include "c9_test_parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cosim::structure;

TEST(Statics, ChainHangingFromApexSettlesToStaticEquilibrium) {
  MsdParameters p = c9::c9_parameters();
  p.support = Support::apex_fixed;
  p.initial_shape.kind = InitialShapeSpec::Kind::hanging;
  p.initial_shape.canopy_angle = 0.0;  // along the axis, unstretched: it drops and bounces
  // Damping for the test: the slowest (payload bounce) mode, omega ~ 24 rad/s,
  // near critical, so that the settling to 1e-7 takes well under 2 s.
  p.line_damping_time = 0.08;
  p.meridional_damping_time = 0.08;
  p.integrator.relative_tolerance = 1e-9;
  p.integrator.position_tolerance = 1e-12;
  p.integrator.velocity_tolerance = 1e-10;
  MsdModel model(p);
  MsdOdeSystem system(model);
  CvodeIntegrator integ(system, 0.0, model.initial_state(), cvode_settings(model));
  integ.advance_to(2.0, 1);
  auto y = integ.state_vector();
  const MsdDiagnostics d = model.diagnose(y.data(), system.warm);
  const auto& m = model.node_mass();
  const double N = p.gores, g = p.gravity;
  const double weight = N * model.total_mass_per_radial() * g;
  std::printf("apex reaction %.9f N, total weight %.9f N, relative error %.2e\n", d.support_reaction, weight,
              d.support_reaction / weight - 1.0);
  EXPECT_NEAR(d.support_reaction / weight, 1.0, 1e-6);
  // Statics: each segment carries the weight of everything below it.
  double below = 0.0, worst = 0.0;
  for (int j = model.nodes() - 2; j >= 0; --j) {
    below += m[j + 1] * g;
    worst = std::max(worst, std::abs(d.segment_tension[j] / below - 1.0));
  }
  std::printf("worst segment tension relative error %.2e\n", worst);
  EXPECT_LT(worst, 1e-6);
  EXPECT_NEAR(d.payload_force, N * m.back() * g, 1e-6 * N * m.back() * g);  // the load cell reads the payload weight
  for (double x : d.x) EXPECT_EQ(x, 0.0);
}

TEST(Energy, ConservedWithoutDampingDragOrPressure) {
  MsdParameters p = c9::c9_parameters();
  p.canopy_nodes = 9;
  p.line_nodes = 5;
  p.support = Support::apex_fixed;
  p.initial_shape.kind = InitialShapeSpec::Kind::hanging;
  p.initial_shape.canopy_angle = 35.0 * 3.14159265358979323846 / 180.0;
  p.line_damping_time = p.meridional_damping_time = 0.0;
  p.normal_damping = 0.0;
  p.line_drag_coefficient = 0.0;
  p.integrator.relative_tolerance = 1e-9;
  p.integrator.position_tolerance = 1e-11;
  p.integrator.velocity_tolerance = 1e-9;
  MsdModel model(p);
  MsdOdeSystem system(model);
  CvodeIntegrator integ(system, 0.0, model.initial_state(), cvode_settings(model));
  auto energy = [&](double* kinetic, double* hoop_ratio) {
    auto y = integ.state_vector();
    const MsdDiagnostics d = model.diagnose(y.data(), system.warm);
    *kinetic = d.kinetic_energy;
    // The hoop fabric's elastic pull (c > w) is not part of this energy: check it stays off.
    *hoop_ratio = 0.0;
    for (int k = 1; k < p.canopy_nodes; ++k)
      *hoop_ratio = std::max(*hoop_ratio, d.x[k] / model.constructed_arc_length()[k]);
    return d.kinetic_energy + d.elastic_energy + d.gravity_energy;
  };
  double ke, ratio;
  const double e0 = energy(&ke, &ratio);
  double drift = 0.0, ke_max = 0.0, ratio_max = 0.0;
  for (int i = 1; i <= 200; ++i) {
    integ.advance_to(i * 0.005, i);
    const double e = energy(&ke, &ratio);
    drift = std::max(drift, std::abs(e - e0));
    ke_max = std::max(ke_max, ke);
    ratio_max = std::max(ratio_max, ratio);
  }
  std::printf("energy over 1 s: max |E - E0| = %.3e J, max kinetic %.3e J, relative %.2e (%ld steps)\n", drift, ke_max,
              drift / ke_max, integ.stats().steps);
  EXPECT_LT(ratio_max, 1.0);  // R < s everywhere: no taut gore
  EXPECT_GT(ke_max, 0.1);     // it really swings
  EXPECT_LT(drift / ke_max, 1e-6);
}

// The power record accounts for every force: along the motion, the rate of
// change of kinetic + elastic + gravity energy (a central difference of E along
// y') equals the sum of the five powers, for a state with pressure, dampers,
// drag and a towed support all working.
TEST(Energy, PowerBudgetClosesOnEveryForce) {
  for (Support support : {Support::released, Support::towed, Support::apex_fixed}) {
    MsdParameters p = c9::c9_parameters();
    p.support = support;
    if (support == Support::towed) p.tow_velocity = p.initial_velocity = -10.0;
    p.payload_drag_area = 0.3;
    MsdModel model(p);
    std::vector<double> dp(model.canopy_nodes());
    for (int k = 0; k < model.canopy_nodes(); ++k) dp[k] = 80.0 * std::cos(0.1 * k);
    model.set_pressure(dp);
    MsdOdeSystem system(model);
    CvodeIntegrator integ(system, 0.0, model.initial_state(), cvode_settings(model));
    integ.advance_to(0.02, 1);  // a moving, stretched, bulged state
    std::vector<double> y = integ.state_vector(), ydot(y.size()), yp(y), ym(y);
    model.rhs(0.02, y.data(), ydot.data(), system.warm);
    const MsdDiagnostics d = model.diagnose(y.data(), system.warm);
    const double eps = 1e-7;
    for (std::size_t i = 0; i < y.size(); ++i) yp[i] += eps * ydot[i], ym[i] -= eps * ydot[i];
    auto energy = [&](std::vector<double>& s) {
      const MsdDiagnostics e = model.diagnose(s.data(), system.warm);
      return e.kinetic_energy + e.elastic_energy + e.gravity_energy;
    };
    const double rate = (energy(yp) - energy(ym)) / (2 * eps);
    const MsdPower& w = d.power;
    const double sum = w.pressure + w.normal_damping + w.meridional_damping + w.drag + w.support;
    const double scale = std::abs(w.pressure) + std::abs(w.normal_damping) + std::abs(w.meridional_damping) +
                         std::abs(w.drag) + std::abs(w.support);
    EXPECT_GT(std::abs(w.pressure), 0.0);
    EXPECT_LE(w.normal_damping, 0.0);
    EXPECT_LE(w.meridional_damping, 0.0);
    EXPECT_LE(w.drag, 0.0);
    EXPECT_NEAR(rate, sum, 1e-6 * scale) << "support " << static_cast<int>(support);
  }
}
