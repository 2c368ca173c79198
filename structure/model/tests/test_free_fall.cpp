// The released system with zero pressure: while no segment is stretched, every
// node accelerates at g. The paper's initial shape has the cone and line
// segments exactly at their constructed length, a knife edge where the
// integrator's position errors (~ its tolerance) switch the springs on and off;
// so the test shrinks the shape by 0.1 % about the payload: every segment is
// then slack, and stays so in the exact solution.
#include "cosim/structure/cvode_integrator.hpp"
#include "cosim/structure/initial_shape.hpp"
#include "cosim/structure/msd_model.hpp"

#include "c9_test_parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cosim::structure;

TEST(FreeFall, EveryNodeAcceleratesAtG) {
  MsdParameters p = c9::c9_parameters();
  p.line_drag_coefficient = 0.0;  // still air would hold the lines back
  MsdModel model(p);
  const ChainShape shape = initial_shape(p);
  std::vector<double> x = shape.x, y = shape.y;
  for (std::size_t k = 0; k < x.size(); ++k) x[k] *= 0.999, y[k] = shape.payload_y + 0.999 * (y[k] - shape.payload_y);
  const auto y0 = model.state_from_shape(x, y, shape.payload_y);
  MsdOdeSystem system(model);
  CvodeIntegrator integ(system, 0.0, y0, cvode_settings(model));
  const double g = p.gravity;
  double worst_v = 0.0, worst_a = 0.0, worst_y = 0.0;
  for (int i = 1; i <= 100; ++i) {
    const double t = i * 5e-3;
    integ.advance_to(t, i);
    auto y = integ.state_vector();
    const MsdDiagnostics d = model.diagnose(y.data(), system.warm);
    for (std::size_t j = 0; j < d.segment_length.size(); ++j)
      ASSERT_LT(d.segment_length[j], model.segments()[j].rest_length) << "segment " << j;
    for (std::size_t k = 0; k < d.v.size(); ++k) {
      worst_v = std::max({worst_v, std::abs(d.v[k] + g * t), std::abs(d.u[k])});
    }
    worst_v = std::max(worst_v, std::abs(d.payload_velocity + g * t));
    worst_a = std::max(worst_a, std::abs(d.payload_acceleration + g));
    worst_y = std::max(worst_y, std::abs(d.payload_position - (y0[model.payload_offset()] - 0.5 * g * t * t)));
  }
  std::printf("free fall 0.5 s: worst velocity error %.2e m/s, payload acceleration %.2e m/s^2, position %.2e m\n",
              worst_v, worst_a, worst_y);
  EXPECT_LT(worst_v, 1e-9);
  EXPECT_LT(worst_a, 1e-9);
  // Positions carry the integrator's truncation error (its first steps are
  // BDF1, not exact for a parabola): bounded by the tolerance, rtol |y| ~ 1e-6 m.
  EXPECT_LT(worst_y, p.integrator.relative_tolerance * 1.3);
}

// Deployment at speed: the same slack chain started with one axial velocity V0
// for every node falls as v = V0 - g t, y = y0 + V0 t - g t^2 / 2.
TEST(FreeFall, InitialVelocityMovesEveryNode) {
  MsdParameters p = c9::c9_parameters();
  p.line_drag_coefficient = 0.0;
  p.initial_velocity = -30.0;
  MsdModel model(p);
  std::vector<double> y0 = model.initial_state();
  for (int k = 0; k < model.nodes(); ++k)
    ASSERT_EQ(y0[model.offset(k) + (model.planar(k) ? 3 : 1)], -30.0) << "node " << k;
  // Shrink the shape as above so that every segment is slack.
  const ChainShape shape = initial_shape(p);
  std::vector<double> x = shape.x, y = shape.y;
  for (std::size_t k = 0; k < x.size(); ++k) x[k] *= 0.999, y[k] = shape.payload_y + 0.999 * (y[k] - shape.payload_y);
  std::vector<double> start = model.state_from_shape(x, y, shape.payload_y);
  for (int k = 0; k < model.nodes(); ++k) start[model.offset(k) + (model.planar(k) ? 3 : 1)] = p.initial_velocity;
  MsdOdeSystem system(model);
  CvodeIntegrator integ(system, 0.0, start, cvode_settings(model));
  const double g = p.gravity, v0 = p.initial_velocity;
  double worst_v = 0.0, worst_y = 0.0;
  for (int i = 1; i <= 50; ++i) {
    const double t = i * 2e-3;
    integ.advance_to(t, i);
    auto s = integ.state_vector();
    const MsdDiagnostics d = model.diagnose(s.data(), system.warm);
    for (std::size_t k = 0; k < d.v.size(); ++k)
      worst_v = std::max({worst_v, std::abs(d.v[k] - (v0 - g * t)), std::abs(d.u[k])});
    worst_y = std::max(worst_y, std::abs(d.payload_position - (shape.payload_y + v0 * t - 0.5 * g * t * t)));
  }
  EXPECT_LT(worst_v, 1e-9);
  EXPECT_LT(worst_y, 1e-5);  // the integrator's tolerance times |y| ~ 3 m
}

// Towed (infinite mass): the payload keeps the tow velocity exactly whatever
// pulls on it, and the support reaction balances the forces on the payload.
TEST(Towed, PayloadMovesAtTheTowVelocity) {
  MsdParameters p = c9::c9_parameters();
  p.support = Support::towed;
  p.tow_velocity = p.initial_velocity = -15.0;
  p.line_drag_coefficient = 0.0;  // the balance below is of the payload node's springs, weight and reaction
  MsdModel model(p);
  std::vector<double> dp(model.canopy_nodes(), 60.0);  // an inflating pressure pulls the lines taut
  model.set_pressure(dp);
  MsdOdeSystem system(model);
  CvodeIntegrator integ(system, 0.0, model.initial_state(), cvode_settings(model));
  const double y_payload0 = model.initial_state()[model.payload_offset()];
  double peak = 0.0;
  for (int i = 1; i <= 40; ++i) {
    const double t = i * 2.5e-3;
    integ.advance_to(t, i);
    auto s = integ.state_vector();
    const MsdDiagnostics d = model.diagnose(s.data(), system.warm);
    ASSERT_EQ(d.payload_velocity, -15.0) << "at t = " << t;
    ASSERT_EQ(d.payload_acceleration, 0.0);
    ASSERT_NEAR(d.payload_position, y_payload0 - 15.0 * t, 1e-9 * 15.0 * t + 1e-12);
    // Payload node: lines' pull - weight + reaction = 0 (per system).
    const double weight = model.node_mass().back() * p.gores * p.gravity;
    ASSERT_NEAR(d.payload_force - weight + d.support_reaction, 0.0, 1e-9 * (std::abs(d.payload_force) + weight));
    peak = std::max(peak, d.payload_force);
  }
  EXPECT_GT(peak, 100.0);  // the pressure pulls the canopy up against the towed payload
}
