#include "cosim/coupler/interface_messages.hpp"

#include "spellings.hpp"

#include <array>

namespace cosim {

using proto::Message;
using proto::MessageType;

Message state_message(long step, double t, double dt, const InterfaceState& s) {
  Message m;
  m.type = MessageType::State;
  m.step = step;
  m.t = t;
  m.dt = dt;
  m.count = static_cast<long>(s.size());
  m.add_array("x", s.x);
  m.add_array("y", s.y);
  m.add_array("u", s.u);
  m.add_array("v", s.v);
  m.scalars = {{"payload_position", s.payload_position},
               {"payload_velocity", s.payload_velocity},
               {"payload_force", s.payload_force}};
  return m;
}

InterfaceState state_from_message(const Message& m) {
  InterfaceState s;
  s.x = m.array("x");
  s.y = m.array("y");
  s.u = m.array("u");
  s.v = m.array("v");
  s.payload_position = m.scalars.at("payload_position");
  s.payload_velocity = m.scalars.at("payload_velocity");
  s.payload_force = m.scalars.at("payload_force");
  return s;
}

Message loads_message(MessageType type, long step, double t, double dt, const std::vector<double>& dp) {
  Message m;
  m.type = type;
  m.step = step;
  m.t = t;
  m.dt = dt;
  m.count = static_cast<long>(dp.size());
  m.add_array("dp", dp);
  return m;
}

InterfaceLoads loads_from_message(const Message& m) { return InterfaceLoads{m.array("dp")}; }

namespace {
constexpr std::array<Spelling<Decision>, 2> kDecisions{
    {{"CONTINUE", Decision::Continue}, {"CONVERGED", Decision::Converged}}};
}  // namespace

const char* to_string(Decision d) { return spelling_of(kDecisions, d); }

// The codec admits only the two spellings (proto/src/codec.cpp).
Decision decision_of(const proto::Message& m) { return value_of(kDecisions, m.decision).value_or(Decision::None); }

void set_decision(proto::Message& m, Decision d) { m.decision = to_string(d); }

}  // namespace cosim
