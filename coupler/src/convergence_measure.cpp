#include "cosim/coupler/convergence_measure.hpp"

#include "cosim/common/log.hpp"
#include "cosim/coupler/participant.hpp"

#include <cmath>
#include <string>

namespace cosim {

ConvergenceMeasure::ConvergenceMeasure(const ImplicitSettings& settings) : settings_(settings) {}

double ConvergenceMeasure::rms(const Eigen::VectorXd& v) {
  return v.size() ? v.norm() / std::sqrt(static_cast<double>(v.size())) : 0.0;
}

ConvergenceMeasure::Result ConvergenceMeasure::measure(const Eigen::VectorXd& x, const Eigen::VectorXd& x_tilde,
                                                       long iteration, long step, double t) const {
  const Eigen::VectorXd residual = x_tilde - x;
  Result result;
  result.rms = rms(residual);
  const bool converged =
      iteration + 1 >= settings_.min_iterations &&
      (result.rms <= settings_.absolute_tolerance || residual.norm() <= settings_.relative_tolerance * x_tilde.norm());
  if (converged) {
    result.verdict = Verdict::Converged;
  } else if (iteration + 1 >= settings_.max_iterations) {
    std::string text = "implicit coupling did not converge in " + std::to_string(settings_.max_iterations) +
                       " iterations at step " + std::to_string(step) + " (t = " + std::to_string(t) +
                       " s): loads residual " + std::to_string(result.rms) + " Pa RMS";
    if (settings_.stop_at_max) throw CouplingError(proto::ErrorCode::SolverFailure, text);
    log::warn(text + "; going on (coupling.implicit.on_max_iterations = \"warn\")");
    result.verdict = Verdict::GiveUp;
  }
  return result;
}

}  // namespace cosim
