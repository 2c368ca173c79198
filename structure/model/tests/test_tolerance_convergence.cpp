// Tightening CVODE's tolerances converges the solution.
//
// (1) A smooth case: the chain hanging on the axis from the fixed apex, with
//     every segment pre-stretched to 1.5x its static stretch, so it oscillates
//     about equilibrium (all modes, real damping) without ever going slack. The
//     error against a tight-tolerance reference, the largest over the motion,
//     falls in proportion to the tolerance on average: a fitted order of 0.65
//     over five decades (CVODE's local error control aims at 1), and every
//     two decades of tolerance lower it (measured: 3x to 240x).
// (2) The C-9 from the paper's initial shape under a pressure pulse. Segments
//     go slack and taut again (the tension-only kink), and lightly damped line
//     modes are resolved only at tight tolerances, so the error is not
//     proportional to the tolerance there; it still converges, monotonically: four
//     decades of tolerance buy at least one decade of error (measured: 4x for
//     the first two decades, 25x for the next two).
// Also: the band solver with its grouped difference Jacobian and the dense
// solver give the same solution.
#include "cosim/structure/cvode_integrator.hpp"
#include "cosim/structure/msd_model.hpp"

#include "c9_test_parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cosim::structure;

namespace {
using LS = IntegratorSettings::LinearSolver;

MsdParameters with_tolerance(MsdParameters p, double rtol, LS solver) {
  p.integrator.linear_solver = solver;
  p.integrator.relative_tolerance = rtol;
  p.integrator.position_tolerance = rtol * 1e-1;  // [m]: positions ~ 1 m
  p.integrator.velocity_tolerance = rtol * 1e1;   // [m/s]: velocities ~ 10 m/s
  return p;
}

MsdParameters axis_chain() {
  MsdParameters p = c9::c9_parameters();
  p.support = Support::apex_fixed;
  p.initial_shape.kind = InitialShapeSpec::Kind::hanging;
  p.initial_shape.canopy_angle = 0.0;
  return p;
}

// Axis chain pre-stretched to 1.5 x the static stretch, 0.05 s: the state at
// every 5 ms (the error is measured over the whole motion, not at one instant,
// where a sign change of the error can make it small by chance).
std::vector<std::vector<double>> run_axis_chain(double rtol, LS solver) {
  MsdModel model(with_tolerance(axis_chain(), rtol, solver));
  auto y = model.initial_state();
  const int M = model.nodes();
  std::vector<double> ypos(M);
  for (int k = 0; k < M; ++k) ypos[k] = y[model.offset(k) + (model.planar(k) ? 1 : 0)];
  double below = 0.0, shift = 0.0;
  std::vector<double> weight_below(M - 1);
  for (int j = M - 2; j >= 0; --j) weight_below[j] = (below += model.node_mass()[j + 1] * 9.80665);
  for (int j = 0; j < M - 1; ++j) {
    shift += 1.5 * weight_below[j] / model.segments()[j].stiffness;  // extra stretch of segment j
    y[model.offset(j + 1) + (model.planar(j + 1) ? 1 : 0)] = ypos[j + 1] - shift;
  }
  MsdOdeSystem system(model);
  CvodeIntegrator integ(system, 0.0, y, cvode_settings(model));
  std::vector<std::vector<double>> samples;
  for (int i = 1; i <= 500; ++i) {
    integ.advance_to(i * 1e-4, i);
    if (i % 50 == 0) samples.push_back(integ.state_vector());
  }
  return samples;
}

// C-9, coupling steps of 1e-4 s with dp changing every step (as from a fluid), 0.02 s.
std::vector<double> run_c9_pulse(double rtol, LS solver) {
  const MsdParameters p = with_tolerance(c9::c9_parameters(), rtol, solver);
  MsdModel model(p);
  MsdOdeSystem system(model);
  CvodeIntegrator integ(system, 0.0, model.initial_state(), cvode_settings(model));
  std::vector<double> dp(p.canopy_nodes);
  for (int i = 0; i < 200; ++i) {
    for (int k = 0; k < p.canopy_nodes; ++k)
      dp[k] = 40.0 * std::sin(60.0 * i * 1e-4 + 1.0) * (1.0 - 0.5 * k / (p.canopy_nodes - 1.0));
    model.set_pressure(dp);
    integ.advance_to((i + 1) * 1e-4, i);
  }
  return integ.state_vector();
}

double position_error(const std::vector<double>& a, const std::vector<double>& b, const MsdModel& m) {
  double e = 0.0;
  for (int k = 0; k < m.nodes(); ++k)
    for (int d = 0; d < (m.planar(k) ? 2 : 1); ++d) e = std::max(e, std::abs(a[m.offset(k) + d] - b[m.offset(k) + d]));
  return e;
}

// The largest position error over the samples of a motion.
double trajectory_error(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b,
                        const MsdModel& m) {
  double e = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) e = std::max(e, position_error(a[k], b[k], m));
  return e;
}

double fitted_order(const std::vector<double>& tols, const std::vector<double>& errors) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = tols.size();
  for (std::size_t i = 0; i < tols.size(); ++i) {
    const double x = std::log10(tols[i]), y = std::log10(errors[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}
}  // namespace

TEST(ToleranceConvergence, SmoothChainErrorIsProportionalToTolerance) {
  const MsdModel layout(axis_chain());
  const auto reference = run_axis_chain(1e-12, LS::band);
  const std::vector<double> tols{1e-3, 1e-4, 1e-5, 1e-6, 1e-7};
  std::vector<double> errors;
  for (double tol : tols) {
    errors.push_back(trajectory_error(run_axis_chain(tol, LS::band), reference, layout));
    std::printf("axis chain, rtol %.0e: max position error %.3e m\n", tol, errors.back());
  }
  // Proportional on average, not decade by decade: CVODE changes its order and
  // steps with the tolerance, and one decade may gain nothing (measured over
  // the motion: 3.1e-6, 3.6e-7, 1.3e-8, 5.1e-8, 4.4e-9 m from 1e-3 to 1e-7).
  for (std::size_t i = 2; i < errors.size(); ++i) EXPECT_LT(errors[i], errors[i - 2]);
  const double order = fitted_order(tols, errors);
  std::printf("axis chain: observed order of the error in the tolerance %.2f\n", order);
  EXPECT_GT(order, 0.6);
  EXPECT_LT(order, 1.3);
  const double band_vs_dense =
      trajectory_error(run_axis_chain(1e-7, LS::dense), run_axis_chain(1e-7, LS::band), layout);
  std::printf("axis chain: band vs dense at rtol 1e-7: %.3e m\n", band_vs_dense);
  EXPECT_LT(band_vs_dense, 2 * errors.back());
}

TEST(ToleranceConvergence, C9UnderPressurePulseConverges) {
  const MsdModel layout(c9::c9_parameters());
  const auto reference = run_c9_pulse(1e-11, LS::band);
  std::vector<double> errors;
  for (double tol : {1e-5, 1e-7, 1e-9}) {
    errors.push_back(position_error(run_c9_pulse(tol, LS::band), reference, layout));
    std::printf("C-9 pulse, rtol %.0e: max position error %.3e m\n", tol, errors.back());
  }
  EXPECT_LT(errors[1], errors[0]);
  EXPECT_LT(errors[2], errors[1]);
  EXPECT_LT(errors[2], 0.1 * errors[0]);
  const double band_vs_dense = position_error(run_c9_pulse(1e-9, LS::dense), run_c9_pulse(1e-9, LS::band), layout);
  std::printf("C-9 pulse: band vs dense at rtol 1e-9: %.3e m\n", band_vs_dense);
  EXPECT_LT(band_vs_dense, 2 * errors.back());
}
