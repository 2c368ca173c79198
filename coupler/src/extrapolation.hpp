// The first iterate of an implicit window (coupling.implicit.extrapolation_order).
//
// Window k runs from t_k to t_k + dt_k and starts with the converged loads at
// t_k, dp_k. Its first iterate, the estimate of the loads at t_k + dt_k, is
//   order 0:  dp_k
//   order 1:  dp_k + (dt_k / dt_{k-1}) (dp_k - dp_{k-1}),
// the line through the loads at the last two window starts (exact for loads
// linear in time); the first window, with no history, takes dp_k. The
// converged answer does not depend on it, only how far the iteration starts
// from it.
#pragma once

#include "cosim/common/state_archive.hpp"

#include <vector>

namespace cosim {

class LoadsExtrapolation {
 public:
  explicit LoadsExtrapolation(int order);
  // First iterate of the window of length dt that starts with the loads dp.
  std::vector<double> first_iterate(const std::vector<double>& dp, double dt) const;
  // That window has converged: dp and dt become the history.
  void window_closed(const std::vector<double>& dp, double dt);
  // Restart: the history (saved or loaded).
  void archive(StateArchive& a);

 private:
  int order_;
  std::vector<double> dp_before_;  // loads at the start of the last converged window
  double dt_before_ = 0.0;         // [s] its length
};

}  // namespace cosim
