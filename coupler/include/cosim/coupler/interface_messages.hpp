// The one place where interface data and protocol messages meet
// (proto/PROTOCOL.md §3.1): STATE carries an InterfaceState, LOADS and the
// fluid's BYE carry InterfaceLoads. Both sides of the coupling engine, the
// stubs' tests and the benchmarks convert through these functions only.
#pragma once

#include "cosim/coupler/interface_state.hpp"
#include "cosim/proto/messages.hpp"

#include <vector>

namespace cosim {

// STATE(step, t, dt): arrays x, y, u, v and the payload scalars.
proto::Message state_message(long step, double t, double dt, const InterfaceState& s);
InterfaceState state_from_message(const proto::Message& m);

// LOADS (or the fluid's BYE, type Bye and dt = 0): the array dp, count = its size.
proto::Message loads_message(proto::MessageType type, long step, double t, double dt, const std::vector<double>& dp);
InterfaceLoads loads_from_message(const proto::Message& m);

// The decision on the previous iteration that LOADS and BYE carry in implicit
// coupling (PROTOCOL.md §13); on the wire "CONTINUE" / "CONVERGED", absent: None.
enum class Decision { None, Continue, Converged };
const char* to_string(Decision d);  // the wire spelling, "" for None
Decision decision_of(const proto::Message& m);
void set_decision(proto::Message& m, Decision d);

}  // namespace cosim
