// The convergence measure of implicit coupling (PROTOCOL.md §13.2, step 3).
//
// For the loads x sent in an iteration and those the fluid returned for it,
// x~, the residual is r = x~ - x; the window has converged when at least
// min_iterations iterations were made and
//     RMS(r) = |r| / sqrt(n) <= absolute_tolerance_pa   or   |r| <= relative_tolerance |x~|.
// After max_iterations without convergence, on_max_iterations decides: stop
// (SOLVER_FAILURE) or accept the last iterate with a warning.
#pragma once

#include "cosim/coupler/coupling_settings.hpp"

#include <Eigen/Dense>

namespace cosim {

class ConvergenceMeasure {
 public:
  enum class Verdict { Converged, Continue, GiveUp };
  struct Result {
    double rms = 0.0;  // [Pa] RMS of the residual
    Verdict verdict = Verdict::Continue;
  };

  explicit ConvergenceMeasure(const ImplicitSettings& settings);
  // `iteration` counts from 0. GiveUp: max_iterations reached without
  // convergence and on_max_iterations = "warn" (accept the iterate); with
  // "stop" this throws CouplingError(SOLVER_FAILURE) naming step and time.
  Result measure(const Eigen::VectorXd& x, const Eigen::VectorXd& x_tilde, long iteration, long step, double t) const;

  static double rms(const Eigen::VectorXd& v);

 private:
  const ImplicitSettings& settings_;
};

}  // namespace cosim
