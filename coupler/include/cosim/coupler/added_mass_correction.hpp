// The load correction of the explicit scheme's added-mass stabilisation
// (coupling.added_mass; docs/coupling.md, "Added-mass stabilisation").
//
// The structure carries an estimate mu [kg/m^2] of the interface added mass
// implicitly (StructureAdapter::set_interface_added_mass), and the loads it
// receives get back what the fluid's lagged response took away: at canopy
// node i with unit normal n_i (the "upper" side, PROTOCOL.md §3.1),
//     dp_i' = dp_i + mu_i a_i,   a_i = (u_i^n - u_i^{n-1}, v_i^n - v_i^{n-1}) . n_i^n / dt_{n-1},
// the normal acceleration over the last window (0 before the first).
#pragma once

#include "cosim/common/state_archive.hpp"
#include "cosim/coupler/adapters.hpp"
#include "cosim/coupler/coupling_settings.hpp"
#include "cosim/coupler/interface_state.hpp"
#include "cosim/coupler/load_part.hpp"

#include <memory>
#include <vector>

namespace cosim {

// Left unit normal of the apex-to-skirt polyline at each node (central
// differences inside, one-sided at the ends; (0, 1) where two nodes coincide).
void node_normals(const InterfaceState& s, std::vector<double>& nx, std::vector<double>& ny);
// Normal acceleration of each node between two states dt apart, along the
// normals of `after` [m/s^2].
std::vector<double> normal_acceleration(const InterfaceState& before, const InterfaceState& after, double dt);

class AddedMassCorrection : public LoadPart {
 public:
  // mu = settings.mass_per_area at each of the n nodes.
  AddedMassCorrection(const AddedMassSettings& settings, std::size_t n);
  // Gives the structure its added mass; throws CouplingError when it cannot carry one.
  void install(StructureAdapter& solver) const override;
  // dp' = dp + mu a.
  InterfaceLoads window_loads(InterfaceLoads iterate) override;
  // The window from `start` to `end` (dt long) has converged: its normal
  // acceleration corrects the next window's loads.
  void window_closed(const InterfaceState& start, const InterfaceState& end, double dt) override;
  // Restart: the last window's acceleration (saved or loaded).
  void archive(StateArchive& a) override;

 private:
  std::vector<double> mass_per_area_;  // [kg/m^2] at each node
  std::vector<double> acceleration_;   // [m/s^2] normal acceleration of the last window
};

// The explicit scheme's load part: the correction when coupling.added_mass
// is given, none otherwise.
std::unique_ptr<LoadPart> make_added_mass_correction(const AddedMassSettings& settings, std::size_t n);

}  // namespace cosim
