// Interface data through the wire and back: STATE and LOADS keep every value
// bit for bit and carry the fields PROTOCOL.md §3.1 requires.
#include "cosim/coupler/interface_messages.hpp"
#include "cosim/proto/codec.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cosim;
using proto::MessageType;

namespace {

proto::Message through_the_wire(const proto::Message& m) {
  proto::Decoded d = proto::decode(proto::encode(m));
  EXPECT_TRUE(d.ok()) << d.error.text;
  return *d.message;
}

}  // namespace

TEST(InterfaceMessages, StateRoundTripIsBitExact) {
  InterfaceState s;
  s.x = {0.0, 0.1 / 3.0, std::nextafter(1.0, 2.0)};
  s.y = {-5e-310, 2.0, 1e300};
  s.u = {1.0 / 7.0, -0.0, 3.0};
  s.v = {-1.25, 0.5, M_PI};
  s.payload_position = -5.0 / 3.0, s.payload_velocity = -6.28, s.payload_force = 189.125;
  proto::Message m = state_message(7, 0.007, 0.001, s);
  EXPECT_EQ(m.type, MessageType::State);
  EXPECT_EQ(m.step, 7);
  EXPECT_EQ(m.count, 3);
  InterfaceState back = state_from_message(through_the_wire(m));
  EXPECT_EQ(back.x, s.x);
  EXPECT_EQ(back.y, s.y);
  EXPECT_EQ(back.v, s.v);
  EXPECT_TRUE(std::signbit(back.u[1]));
  EXPECT_EQ(back.payload_position, s.payload_position);
  EXPECT_EQ(back.payload_velocity, s.payload_velocity);
  EXPECT_EQ(back.payload_force, s.payload_force);
}

TEST(InterfaceMessages, LoadsAndByeCarryDp) {
  const std::vector<double> dp = {12.5, -0.1, 1.0 / 3.0};
  proto::Message loads = through_the_wire(loads_message(MessageType::Loads, 3, 0.3, 0.1, dp));
  EXPECT_EQ(loads.type, MessageType::Loads);
  EXPECT_EQ(loads.count, 3);
  EXPECT_DOUBLE_EQ(loads.dt, 0.1);
  EXPECT_EQ(loads_from_message(loads).dp, dp);
  proto::Message bye = through_the_wire(loads_message(MessageType::Bye, 30, 3.0, 0.0, dp));
  EXPECT_EQ(bye.type, MessageType::Bye);
  EXPECT_EQ(loads_from_message(bye).dp, dp);
}

TEST(InterfaceMessages, DecisionTravelsAsItsWireSpelling) {
  const std::vector<double> dp = {1.0, 2.0};
  for (Decision d : {Decision::Continue, Decision::Converged}) {
    proto::Message loads = loads_message(MessageType::Loads, 3, 0.3, 0.1, dp);
    loads.version = 2;
    loads.iteration = 1;
    set_decision(loads, d);
    EXPECT_EQ(loads.decision, d == Decision::Continue ? "CONTINUE" : "CONVERGED");
    EXPECT_EQ(decision_of(through_the_wire(loads)), d);
  }
  EXPECT_EQ(decision_of(loads_message(MessageType::Loads, 3, 0.3, 0.1, dp)), Decision::None);
  EXPECT_STREQ(to_string(Decision::None), "");
}
