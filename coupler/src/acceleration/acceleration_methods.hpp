// The acceleration methods behind make_acceleration() (see cosim/coupler/acceleration.hpp).
#pragma once

#include "cosim/coupler/acceleration.hpp"

#include <deque>

namespace cosim {

class ConstantRelaxation : public Acceleration {
 public:
  explicit ConstantRelaxation(double omega);
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& x_tilde) override;
  void end_step() override;

 private:
  double omega_;
};

class Aitken : public Acceleration {
 public:
  explicit Aitken(double initial);
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& x_tilde) override;
  void end_step() override;

 private:
  double initial_, omega_;
  bool have_previous_ = false;
  Eigen::VectorXd previous_residual_;
};

class IqnIls : public Acceleration {
 public:
  IqnIls(double omega, int reuse_steps, double epsilon);
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& x_tilde) override;
  void end_step() override;
  // Times the secant model was discarded because an iterate's residual grew
  // past kRestartGrowth times the step's first residual (see iqn_ils.cpp).
  long restarts() const override { return restarts_; }
  // The columns of the kept steps and the restart count.
  void archive(StateArchive& a) override;

  static constexpr double kRestartGrowth = 10.0;

 private:
  struct Column {
    Column(Eigen::VectorXd r, Eigen::VectorXd x) : dr(std::move(r)), dx_tilde(std::move(x)) {}
    Eigen::VectorXd dr, dx_tilde;
  };
  double omega_;
  int reuse_steps_;
  double epsilon_;
  bool have_previous_ = false;
  Eigen::VectorXd previous_residual_, previous_output_;
  double first_residual_norm_ = 0.0;            // of this step's first iteration
  Eigen::VectorXd best_input_, best_residual_;  // the smallest residual of this step
  long restarts_ = 0;
  std::deque<Column> current_;
  std::deque<std::deque<Column>> history_;
};

}  // namespace cosim
