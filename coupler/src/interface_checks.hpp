// Checks of what a solver hands to the coupling engine before it goes on the
// wire: the interface's size and finite values (PROTOCOL.md §3: a NaN must be
// this side's SOLVER_FAILURE, not the peer's NON_FINITE).
#pragma once

#include "cosim/coupler/interface_state.hpp"

#include <vector>

namespace cosim {

// Throws CouplingError(SOLVER_FAILURE) naming `what`, the step and the node.
void check_finite(const std::vector<double>& values, const char* what, long step, std::size_t n);
void check_state(const InterfaceState& s, long step, std::size_t n);
// Bit for bit the same state (a restarted peer's against a checkpoint).
bool same_state(const InterfaceState& a, const InterfaceState& b);

}  // namespace cosim
