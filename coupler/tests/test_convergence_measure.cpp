// The convergence measure of implicit coupling on known vectors against its
// formula: converged when RMS(r) <= absolute_tolerance_pa or
// |r| <= relative_tolerance |x~| (r = x~ - x), after min_iterations.
#include "cosim/coupler/convergence_measure.hpp"

#include "cosim/coupler/participant.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cosim;
using Verdict = ConvergenceMeasure::Verdict;

namespace {

// x = (1, 2, 3, 4), x~ = (1.5, 2, 3, 4): r = (0.5, 0, 0, 0), |r| = 0.5,
// RMS(r) = 0.25, |x~| = sqrt(31.25) = 5.5902, |r| / |x~| = 0.089443.
const Eigen::VectorXd kX = (Eigen::VectorXd(4) << 1, 2, 3, 4).finished();
const Eigen::VectorXd kXTilde = (Eigen::VectorXd(4) << 1.5, 2, 3, 4).finished();

ImplicitSettings tolerances(double absolute, double relative) {
  ImplicitSettings s;
  s.absolute_tolerance = absolute;
  s.relative_tolerance = relative;
  return s;
}

}  // namespace

TEST(ConvergenceMeasure, RmsOfTheResidual) {
  ImplicitSettings s = tolerances(0.0, 0.0);
  EXPECT_DOUBLE_EQ(ConvergenceMeasure(s).measure(kX, kXTilde, 0, 0, 0.0).rms, 0.25);
  EXPECT_DOUBLE_EQ(ConvergenceMeasure::rms((Eigen::VectorXd(2) << 3, 4).finished()), 5.0 / std::sqrt(2.0));
  EXPECT_EQ(ConvergenceMeasure::rms(Eigen::VectorXd(0)), 0.0);
}

TEST(ConvergenceMeasure, AbsoluteToleranceIsOnTheRms) {
  ImplicitSettings at = tolerances(0.25, 0.0), below = tolerances(0.2499, 0.0);
  EXPECT_EQ(ConvergenceMeasure(at).measure(kX, kXTilde, 0, 0, 0.0).verdict, Verdict::Converged);
  EXPECT_EQ(ConvergenceMeasure(below).measure(kX, kXTilde, 0, 0, 0.0).verdict, Verdict::Continue);
}

TEST(ConvergenceMeasure, RelativeToleranceIsAgainstTheOutput) {
  const double ratio = 0.5 / std::sqrt(31.25);  // 0.089443
  ImplicitSettings above = tolerances(0.0, ratio * (1 + 1e-9)), below = tolerances(0.0, ratio * (1 - 1e-9));
  EXPECT_EQ(ConvergenceMeasure(above).measure(kX, kXTilde, 0, 0, 0.0).verdict, Verdict::Converged);
  EXPECT_EQ(ConvergenceMeasure(below).measure(kX, kXTilde, 0, 0, 0.0).verdict, Verdict::Continue);
}

TEST(ConvergenceMeasure, MinIterationsBeforeConvergence) {
  ImplicitSettings s = tolerances(1.0, 1.0);
  s.min_iterations = 3;
  ConvergenceMeasure measure(s);
  EXPECT_EQ(measure.measure(kX, kX, 0, 0, 0.0).verdict, Verdict::Continue);  // r = 0, but too early
  EXPECT_EQ(measure.measure(kX, kX, 1, 0, 0.0).verdict, Verdict::Continue);
  EXPECT_EQ(measure.measure(kX, kX, 2, 0, 0.0).verdict, Verdict::Converged);
}

TEST(ConvergenceMeasure, MaxIterationsStopsOrWarns) {
  ImplicitSettings s = tolerances(0.0, 0.0);
  s.max_iterations = 4;
  EXPECT_EQ(ConvergenceMeasure(s).measure(kX, kXTilde, 2, 7, 0.5).verdict, Verdict::Continue);
  try {
    ConvergenceMeasure(s).measure(kX, kXTilde, 3, 7, 0.5);
    FAIL() << "no error at max_iterations";
  } catch (const CouplingError& e) {
    EXPECT_EQ(e.code(), proto::ErrorCode::SolverFailure);
    EXPECT_NE(e.text().find("did not converge in 4 iterations at step 7"), std::string::npos) << e.text();
  }
  s.stop_at_max = false;
  EXPECT_EQ(ConvergenceMeasure(s).measure(kX, kXTilde, 3, 7, 0.5).verdict, Verdict::GiveUp);
}
