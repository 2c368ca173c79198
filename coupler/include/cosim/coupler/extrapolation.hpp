// The first iterate of an implicit window (coupling.implicit.extrapolation_order).
//
// Window k runs from t_k to t_k + dt_k and starts with the converged loads at
// t_k, dp_k. Its first iterate, the estimate of the loads at t_k + dt_k, is
//   order 0:  dp_k
//   order 1:  dp_k + (dt_k / dt_{k-1}) (dp_k - dp_{k-1}),
//             the line through the loads at the last two window starts (exact
//             for loads linear in time);
//   order 2:  the parabola through the loads at the last three window starts,
//             dp_k L_k + dp_{k-1} L_{k-1} + dp_{k-2} L_{k-2} with the Lagrange
//             weights at t_k + dt_k (3, -3, 1 for equal windows; exact for
//             loads quadratic in time).
// A window with less history takes the highest order it has (the first
// window: dp_k).
//
// Base (coupling.implicit.extrapolation_base): "fluid_loads" extrapolates the
// fluid's loads as above. "accepted_loads" keeps the extrapolated change of
// the fluid's loads but starts it from a_k, the iterate the last window
// accepted (the loads the structure was given for t_k):
//   x_0 = a_k + (E(dp)(t_k + dt_k) - dp_k),   order 1: a_k + (dt_k / dt_{k-1}) (dp_k - dp_{k-1}).
// a_k and dp_k differ by the last window's residual, which changes little from
// window to window; the fluid's loads dp carry it, the accepted iterates do
// not, and the fluid's loads change more smoothly between windows than the
// accepted iterates (each a quasi-Newton correction of its own).
// The converged answer does not depend on any of this, only how far the
// iteration starts from it.
#pragma once

#include "cosim/common/state_archive.hpp"

#include <vector>

namespace cosim {

class LoadsExtrapolation {
 public:
  LoadsExtrapolation(int order, bool from_accepted);
  // First iterate of the window of length dt that starts with the fluid's loads dp.
  std::vector<double> first_iterate(const std::vector<double>& dp, double dt) const;
  // That window has converged on the iterate `accepted`: dp and dt become the history.
  void window_closed(const std::vector<double>& dp, double dt, const std::vector<double>& accepted);
  // Restart: the history (saved or loaded).
  void archive(StateArchive& a);

 private:
  int order_;
  bool from_accepted_;
  std::vector<double> accepted_;    // the iterate the last converged window accepted ("accepted_loads")
  std::vector<double> dp_before_;   // loads at the start of the last converged window
  double dt_before_ = 0.0;          // [s] its length
  std::vector<double> dp_before2_;  // loads at the start of the window before it (order 2)
  double dt_before2_ = 0.0;         // [s] its length
};

}  // namespace cosim
