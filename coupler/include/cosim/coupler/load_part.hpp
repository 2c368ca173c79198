// A part of a structure-side scheme that turns the loads the fluid sent
// (the iterate) into the loads the structure advances with: the explicit
// scheme's added-mass correction (added_mass_correction.hpp), the implicit
// scheme's load interpolation (load_interpolation.hpp). A scheme without one
// hands the iterate's loads on as they are.
#pragma once

#include "cosim/common/state_archive.hpp"
#include "cosim/coupler/adapters.hpp"
#include "cosim/coupler/interface_state.hpp"

namespace cosim {

class LoadPart {
 public:
  virtual ~LoadPart() = default;
  // Gives the structure what the part needs of it; throws CouplingError when
  // the structure cannot follow the part's loads.
  virtual void install(StructureAdapter& solver) const = 0;
  // The loads the structure advances with over the open window.
  virtual InterfaceLoads window_loads(InterfaceLoads iterate) = 0;
  // The window from `start` to `end` (dt long) has converged: its last
  // iterate stands.
  virtual void window_closed(const InterfaceState& start, const InterfaceState& end, double dt) = 0;
  // Restart: the part's state between windows (saved or loaded).
  virtual void archive(StateArchive& a) = 0;
};

}  // namespace cosim
