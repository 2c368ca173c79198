// Acceleration of the fixed-point iteration of implicit coupling.
//
// Within one time step the coupled solvers act as a map x -> x~ = H(x) on the
// interface loads x (dp at the structure nodes); the step has converged when
// the residual r = x~ - x is small. An Acceleration turns the iterates into the
// next input x_{k+1}. One file per method in src/acceleration/:
//   constant   x_{k+1} = x_k + omega r_k
//   aitken     the same with omega from Aitken's delta-squared (Irons & Tuck 1969;
//              Kuettler & Wall 2008), reset to the initial value each step
//   iqn-ils    interface quasi-Newton with an approximation of the inverse
//              Jacobian from least squares (Degroote, Bathe & Vierendeels 2009),
//              QR filtering of nearly dependent columns, and reuse of the
//              columns of earlier time steps
#pragma once

#include "cosim/common/state_archive.hpp"

#include <Eigen/Dense>

#include <memory>
#include <string>

namespace cosim {

// coupling.implicit.acceleration.type: "constant", "aitken" or "iqn-ils".
enum class AccelerationType { Constant, Aitken, IqnIls };
const char* to_string(AccelerationType type);  // the case-file spelling

struct AccelerationSettings {
  AccelerationType type = AccelerationType::IqnIls;
  double relaxation = 0.5;       // omega: constant; Aitken's and IQN-ILS's first iteration
  int reuse_steps = 8;           // iqn-ils: time steps whose columns are kept
  double filter_epsilon = 1e-8;  // iqn-ils: QR filter, drop a column when |R_ii| < eps |v_i|
};

class Acceleration {
 public:
  virtual ~Acceleration() = default;
  // x: the input of this iteration; x_tilde: what the solvers returned for it.
  virtual Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& x_tilde) = 0;
  // The time step is over: forget its iterates (IQN-ILS keeps its columns).
  virtual void end_step() = 0;
  // Times the method discarded its model and restarted (IQN-ILS's safeguard).
  virtual long restarts() const { return 0; }
  // Restart: what the method keeps from one time step to the next (saved or
  // loaded between steps); constant relaxation and Aitken keep nothing.
  virtual void archive(StateArchive& /*a*/) {}
};

std::unique_ptr<Acceleration> make_acceleration(const AccelerationSettings& settings);

}  // namespace cosim
