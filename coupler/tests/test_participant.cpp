// Participant over a real ipc socket, both sides in one process (two threads):
// handshake, refusals, timeouts, peer loss, step checks.
#include "cosim/coupler/coupling_engine.hpp"
#include "cosim/coupler/participant.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <thread>

using namespace cosim;
using proto::ErrorCode;
using proto::MessageType;

namespace {

int g_counter = 0;

ParticipantOptions options(Role role, const std::string& endpoint, const std::string& token = "t0k3n") {
  return test_support::participant_options(role, endpoint, token);
}

std::string endpoint() {
  return "ipc:///tmp/cosim-participant-test-" + std::to_string(::getpid()) + "-" + std::to_string(++g_counter);
}

ErrorCode code_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const CouplingError& e) {
    return e.code();
  }
  return ErrorCode::SolverFailure;  // "no error" sentinel for these tests
}

InterfaceState state(std::size_t n) {
  InterfaceState s;
  s.x.assign(n, 1.0), s.y.assign(n, 2.0), s.u.assign(n, 0.0), s.v.assign(n, -1.0);
  return s;
}

}  // namespace

TEST(Participant, HandshakeAgreesOnSize) {
  std::string ep = endpoint();
  Participant fluid(options(Role::Fluid, ep));
  auto structure_side = std::async(std::launch::async, [&] {
    Participant s(options(Role::Structure, ep));
    long n = s.handshake(25);
    s.send(state_message(0, 0.0, 0.0, state(25)));
    return n;
  });
  EXPECT_EQ(fluid.handshake(0), 25);
  proto::Message m = fluid.receive_step({MessageType::State}, 0, 0.0, 0.0);
  EXPECT_EQ(state_from_message(m).v[3], -1.0);
  EXPECT_EQ(structure_side.get(), 25);
  EXPECT_EQ(fluid.peer_name(), "test-structure");
}

TEST(Participant, WrongTokenIsRefusedOnBothSides) {
  std::string ep = endpoint();
  Participant fluid(options(Role::Fluid, ep, "right"));
  auto structure_side = std::async(std::launch::async, [&] {
    Participant s(options(Role::Structure, ep, "wrong"));
    return code_of([&] { s.handshake(25); });
  });
  EXPECT_EQ(code_of([&] { fluid.handshake(0); }), ErrorCode::BadToken);
  EXPECT_EQ(structure_side.get(), ErrorCode::BadToken);
}

TEST(Participant, SizeMismatchIsRefused) {
  std::string ep = endpoint();
  Participant fluid(options(Role::Fluid, ep));
  auto structure_side = std::async(std::launch::async, [&] {
    Participant s(options(Role::Structure, ep));
    return code_of([&] { s.handshake(1); });
  });
  EXPECT_EQ(code_of([&] { fluid.handshake(0); }), ErrorCode::SizeMismatch);
  EXPECT_EQ(structure_side.get(), ErrorCode::SizeMismatch);
}

// A restarted run: both sides must continue from the checkpoint of the same
// step; a new run against a restarted one, or two steps, are refused.
TEST(Participant, RestartStepMismatchIsRefused) {
  for (auto [structure_step, fluid_step] : {std::pair<long, long>{40, 75}, {-1, 75}, {75, -1}}) {
    std::string ep = endpoint();
    Participant fluid(options(Role::Fluid, ep));
    auto structure_side = std::async(std::launch::async, [&, structure_step = structure_step] {
      Participant s(options(Role::Structure, ep));
      return code_of([&] { s.handshake(3, cosim::SchemeKind::Explicit, structure_step); });
    });
    EXPECT_EQ(code_of([&, fluid_step = fluid_step] { fluid.handshake(0, cosim::SchemeKind::Explicit, fluid_step); }),
              ErrorCode::RestartMismatch);
    EXPECT_EQ(structure_side.get(), ErrorCode::RestartMismatch);
  }
  std::string ep = endpoint();
  Participant fluid(options(Role::Fluid, ep));
  auto structure_side = std::async(std::launch::async, [&] {
    Participant s(options(Role::Structure, ep));
    return s.handshake(3, cosim::SchemeKind::Implicit, 75);
  });
  EXPECT_EQ(fluid.handshake(0, cosim::SchemeKind::Implicit, 75), 3);
  EXPECT_EQ(structure_side.get(), 3);
}

TEST(Participant, SilentPeerTimesOut) {
  std::string ep = endpoint();
  Participant fluid(options(Role::Fluid, ep));
  auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(code_of([&] { fluid.handshake(0); }), ErrorCode::Timeout);
  double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(waited, 0.95);
  EXPECT_LT(waited, 2.0);
}

TEST(Participant, LostPeerIsDetectedBeforeTheTimeout) {
  std::string ep = endpoint();
  auto o = options(Role::Fluid, ep);
  o.timeout = 10.0;
  Participant fluid(o);
  std::promise<void> handshake_done;
  std::thread structure_side([&] {
    Participant s(options(Role::Structure, ep));
    s.handshake(5);
    handshake_done.set_value();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  });  // s is destroyed: its connection closes
  fluid.handshake(0);
  handshake_done.get_future().wait();
  auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(code_of([&] { fluid.receive({MessageType::State}, "STATE"); }), ErrorCode::PeerLost);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
  structure_side.join();
}

TEST(Participant, StepAndTimeMismatchAreErrorsTheSenderHears) {
  std::string ep = endpoint();
  Participant fluid(options(Role::Fluid, ep));
  auto structure_side = std::async(std::launch::async, [&] {
    Participant s(options(Role::Structure, ep));
    s.handshake(3);
    s.send(state_message(4, 0.0, 0.0, state(3)));
    return code_of([&] { s.receive({MessageType::Loads}, "LOADS"); });
  });
  fluid.handshake(0);
  EXPECT_EQ(code_of([&] { fluid.receive_step({MessageType::State}, 0, 0.0, 0.0); }), ErrorCode::StepMismatch);
  EXPECT_EQ(structure_side.get(), ErrorCode::StepMismatch);  // told by the fluid's ERROR
}

TEST(Participant, WrongArraySizeAfterHandshakeIsAnError) {
  std::string ep = endpoint();
  Participant fluid(options(Role::Fluid, ep));
  auto structure_side = std::async(std::launch::async, [&] {
    Participant s(options(Role::Structure, ep));
    s.handshake(3);
    s.send(state_message(0, 0.0, 0.0, state(4)));
    return code_of([&] { s.receive({MessageType::Loads}, "LOADS"); });
  });
  fluid.handshake(0);
  EXPECT_EQ(code_of([&] { fluid.receive_step({MessageType::State}, 0, 0.0, 0.0); }), ErrorCode::SizeMismatch);
  EXPECT_EQ(structure_side.get(), ErrorCode::SizeMismatch);
}

TEST(Participant, SameTimeTolerance) {
  EXPECT_TRUE(same_time(1.0, 1.0 + 1e-12));
  EXPECT_FALSE(same_time(1.0, 1.0 + 1e-6));
  EXPECT_TRUE(same_time(0.0, 1e-10));
}

// coupling.spin_wait_s: a message that arrives while the receiver polls is
// taken as it would be by the blocking wait, and the timeout still holds.
TEST(Participant, SpinWaitReceivesAndStillTimesOut) {
  std::string ep = endpoint();
  ParticipantOptions fo = options(Role::Fluid, ep);
  fo.spin_wait = 0.5;
  Participant fluid(fo);
  auto structure_side = std::async(std::launch::async, [&] {
    ParticipantOptions so = options(Role::Structure, ep);
    so.spin_wait = 0.5;
    Participant s(so);
    long n = s.handshake(25);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // arrives during the fluid's spin
    s.send(state_message(0, 0.0, 0.0, state(25)));
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // then stays silent past the timeout
    return n;
  });
  EXPECT_EQ(fluid.handshake(0), 25);
  EXPECT_EQ(state_from_message(fluid.receive_step({MessageType::State}, 0, 0.0, 0.0)).v[3], -1.0);
  auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(code_of([&] { fluid.receive_step({MessageType::State}, 1, 0.0, 0.0); }), ErrorCode::Timeout);
  double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(waited, 0.95);
  EXPECT_LT(waited, 1.5);
  EXPECT_EQ(structure_side.get(), 25);
}
