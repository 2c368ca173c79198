// One side of a coupling: a ZeroMQ PAIR socket with the protocol's handshake,
// validated send/receive, timeouts and peer-loss detection (of the peer's own
// connection: other processes may connect to the fluid's endpoint).
//
// The fluid binds the endpoint and answers the handshake; the structure
// connects and sends HELLO. Every receive waits at most its timeout, watches
// the socket monitor for the peer's disconnection, and stops on SIGINT/SIGTERM.
// Any failure throws CouplingError; a failure detected on this side is first
// reported to the peer with an ERROR message (send_error()).
#pragma once

#include "cosim/coupler/coupling_settings.hpp"
#include "cosim/proto/codec.hpp"
#include "cosim/proto/messages.hpp"

#include <zmq.hpp>

#include <atomic>
#include <functional>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <thread>

namespace cosim {

enum class Role { Fluid, Structure };
const char* to_string(Role r);

class CouplingError : public std::runtime_error {
 public:
  CouplingError(proto::ErrorCode code, const std::string& text, bool from_peer = false);
  proto::ErrorCode code() const { return code_; }
  bool from_peer() const { return from_peer_; }
  const std::string& text() const { return text_; }

 private:
  proto::ErrorCode code_;
  std::string text_;
  bool from_peer_;
};

struct ParticipantOptions {
  Role role = Role::Fluid;
  std::string endpoint;             // ipc://... or tcp://host:port
  std::string token;                // this run's token (from the launcher)
  std::string name;                 // program name, shown to the peer
  double timeout = 60.0;            // [s] per receive once running
  double handshake_timeout = 30.0;  // [s] for HELLO/ACCEPT
  // [s] before blocking on a receive, poll the socket for this long (yielding
  // the core between polls): a process that blocks for the peer's solve pays
  // the wake-up of its own thread on every message (coupling.spin_wait_s).
  double spin_wait = 0.0;
  // CURVE (ZeroMQ's authenticated encryption, RFC 26) when `secret_key` is
  // set: Z85 keys, 40 characters each. The fluid (server) admits only a client
  // whose public key is `peer_key`; the structure (client) checks that the
  // server's is `peer_key`. PROTOCOL.md §2.
  std::string secret_key, public_key, peer_key;
};

// The CURVE keys of this side from the environment (COSIM_CURVE_SECRET_KEY,
// COSIM_CURVE_PUBLIC_KEY, COSIM_CURVE_PEER_KEY); all three or none.
void curve_keys_from_environment(ParticipantOptions& options);

class Participant {
 public:
  explicit Participant(ParticipantOptions options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // The structure offers its interface size; the fluid accepts any size >= 2.
  // Returns the agreed size; both sides then check every LOADS/STATE against it.
  // `scheme` must match the peer's; it fixes the
  // protocol version of the conversation (explicit: 1, implicit: 2).
  // `restart_step` (>= 0) is the checkpoint step a restarted run continues
  // from: the fluid refuses a structure that restarts from another step, or
  // starts anew (RESTART_MISMATCH); -1: a new run.
  long handshake(long interface_size, SchemeKind scheme = SchemeKind::Explicit, long restart_step = -1);

  // Sends `m` stamped with the conversation's version.
  void send(proto::Message m);
  // Receives one valid message of an `allowed` type (ERROR from the peer throws
  // with from_peer() set). `what` names the wait in error messages.
  proto::Message receive(std::initializer_list<proto::MessageType> allowed, const std::string& what);
  // The same with `what` worded only for an error, so that the common path builds no strings.
  using Describe = std::function<std::string()>;
  proto::Message receive(std::initializer_list<proto::MessageType> allowed, const Describe& what);
  // Also checks step and t (and dt when dt >= 0; BYE has none) against this side's own.
  proto::Message receive_step(std::initializer_list<proto::MessageType> allowed, long step, double t, double dt);

  // Tells the peer why this side stops; never throws.
  void send_error(proto::ErrorCode code, const std::string& text) noexcept;
  // Reports a protocol violation to the peer (ERROR) and throws it.
  [[noreturn]] void fail(proto::ErrorCode code, const std::string& text);

  const std::string& peer_name() const { return peer_name_; }
  long interface_size() const { return size_; }
  int version() const { return version_; }
  Role role() const { return options_.role; }

 private:
  // `what` describes the awaited message; it is only called to word an error.
  proto::Message receive_any(double timeout, const Describe& what);
  void spin_until_readable(zmq::pollitem_t& item, double seconds);
  proto::Message receive_checked(std::initializer_list<proto::MessageType> allowed, const Describe& what);
  bool peer_disconnected();

  ParticipantOptions options_;
  zmq::context_t context_;
  zmq::socket_t socket_, monitor_;
  void start_zap_handler();

  std::thread zap_thread_;  // the fluid's ZAP handler (CURVE)
  std::atomic<bool> zap_stop_{false};
  bool connected_ = false;  // handshake done: a disconnect now means the peer is lost
  int peer_fd_ = -1;        // fluid: the descriptor of the connection the HELLO came in on
  bool peer_lost_ = false;  // the peer's connection reported DISCONNECTED
  long size_ = 0;
  int version_ = proto::kMinVersion;
  std::string peer_name_ = "peer";
};

// Times on the wire are compared with this relative tolerance, so that a peer
// that accumulates t differently (another language) still agrees.
bool same_time(double a, double b);

}  // namespace cosim
