// The loads' time profile within a window (coupling.implicit.load_interpolation;
// docs/coupling.md, "Loads within a window").
//
// The implicit scheme's iterate is the fluid's loads at t_n+1. Held over the
// whole window they are a backward-Euler quadrature of the load's impulse,
// first order in dt whatever the solvers' orders. "linear" gives the structure
// dp(t) = dp_n + (t - t_n)/dt (dp_n+1 - dp_n) instead: dp_n the loads of the
// last window's converged (last) iterate, fixed during this window's
// iterations; the trapezoidal rule, second order. The first window has no
// dp_n and holds its loads. Against a fluid's added mass mu per area the
// converged steps are stable only for mu <= 3 m (m the structure's mass per
// area; docs/coupling.md, "Stability"): not for a parachute's cloth.
// "blend" holds w dp_n+1 + (1 - w) dp_n over the window instead: the same
// impulse as the trapezoidal rule at w = 1/2, stable at every mu for
// w >= 1/2, second order at w = 1/2 and first order otherwise with an error
// 2w - 1 times the held loads'.
#pragma once

#include "cosim/common/state_archive.hpp"
#include "cosim/coupler/adapters.hpp"
#include "cosim/coupler/coupling_settings.hpp"
#include "cosim/coupler/interface_state.hpp"
#include "cosim/coupler/load_part.hpp"

#include <memory>
#include <vector>

namespace cosim {

// "linear" or "blend": the loads at the window's start are part of its loads.
class LoadInterpolation : public LoadPart {
 public:
  explicit LoadInterpolation(const ImplicitSettings& settings);
  // Throws CouplingError when linear and the structure cannot follow a load linear in time.
  void install(StructureAdapter& solver) const override;
  // The loads of this iterate (the loads at t_n+1), with the window's start
  // loads when linear, blended with them when "blend"; remembers the
  // iterate's own loads as the window's possible last iterate.
  InterfaceLoads window_loads(InterfaceLoads at_end) override;
  // The window has converged: its last iterate's loads start the next window.
  void window_closed(const InterfaceState& start, const InterfaceState& end, double dt) override;
  // Restart: the start loads of the next window (saved or loaded).
  void archive(StateArchive& a) override;

 private:
  bool linear_;
  double end_weight_;          // w of "blend"; 1 otherwise
  std::vector<double> start_;  // loads at the open window's start t_n [Pa]; empty before the first window closes
  std::vector<double> last_;   // loads of the window's last iterate [Pa]
};

// The implicit scheme's load part: the interpolation for "linear" and
// "blend", none for "constant" (the iterate's loads held over the window).
std::unique_ptr<LoadPart> make_load_interpolation(const ImplicitSettings& settings);

}  // namespace cosim
