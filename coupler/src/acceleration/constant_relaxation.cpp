// Constant under-relaxation: x_{k+1} = x_k + omega (x~_k - x_k), evaluated as
// (1 - omega) x_k + omega x~_k so that omega = 1 hands on x~_k exactly (a
// repeated step then sees the solver's own answer, bit for bit).
#include "acceleration_methods.hpp"

namespace cosim {

ConstantRelaxation::ConstantRelaxation(double omega) : omega_(omega) {}

Eigen::VectorXd ConstantRelaxation::next(const Eigen::VectorXd& x, const Eigen::VectorXd& x_tilde) {
  return (1.0 - omega_) * x + omega_ * x_tilde;
}

void ConstantRelaxation::end_step() {}

}  // namespace cosim
