// What crosses the fluid-structure interface, in SI units.
#pragma once

#include <vector>

namespace cosim {

// The structure's side of the interface at one instant: the canopy nodes from
// apex to skirt in the meridian half-plane (r, y), and the payload.
struct InterfaceState {
  std::vector<double> x, y;       // node positions: radial r [m], axial y [m]
  std::vector<double> u, v;       // node velocities: radial [m/s], axial [m/s]
  double payload_position = 0.0;  // payload axial position [m]
  double payload_velocity = 0.0;  // payload axial velocity [m/s]
  double payload_force = 0.0;     // line tension at the payload, the load-cell reading [N]
  std::size_t size() const { return x.size(); }
};

// Its members for a state list (cosim/common/state_fields.hpp).
template <class Field>
void visit_state(InterfaceState& s, Field&& field) {
  field("x", s.x), field("y", s.y), field("u", s.u), field("v", s.v), field("payload_position", s.payload_position);
  field("payload_velocity", s.payload_velocity), field("payload_force", s.payload_force);
}

// The fluid's side: pressure difference at the structure's canopy nodes,
// lower (concave, inside) surface minus upper surface [Pa].
// Over a coupling window [t, t + dt] the structure holds dp (the loads at
// t + dt) constant, or, when dp_start is given (the loads at t, the last
// window's converged ones; coupling.implicit.load_interpolation "linear"),
// sees dp_start + (s - t)/dt (dp - dp_start) at time s.
struct InterfaceLoads {
  std::vector<double> dp;
  std::vector<double> dp_start = {};  // empty: dp held over the window
};

}  // namespace cosim
