#include "cosim/coupler/participant.hpp"

#include "cosim/common/interrupt.hpp"

#include <zmq.h>
#include <zmq_addon.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <thread>

namespace cosim {

using proto::ErrorCode;
using proto::Message;
using proto::MessageType;

const char* to_string(Role r) { return r == Role::Fluid ? "fluid" : "structure"; }

CouplingError::CouplingError(ErrorCode code, const std::string& text, bool from_peer)
    : std::runtime_error(std::string(proto::to_string(code)) + ": " + text),
      code_(code),
      text_(text),
      from_peer_(from_peer) {}

bool same_time(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); }

namespace {

std::string monitor_address(const void* self) {
  std::ostringstream s;
  s << "inproc://monitor-" << self;
  return s.str();
}

std::string format_seconds(double s) {
  std::ostringstream out;
  out << s << " s";
  return out.str();
}

}  // namespace

Participant::Participant(ParticipantOptions options)
    : options_(std::move(options)), context_(1), socket_(context_, zmq::socket_type::pair) {
  // A BYE or ERROR sent just before closing must still reach the peer.
  socket_.set(zmq::sockopt::linger, 1000);
  socket_.set(zmq::sockopt::sndtimeo, static_cast<int>(options_.timeout * 1000));
  // A peer, or a stranger before the handshake, must not make this side buffer
  // a frame larger than any the protocol allows (PROTOCOL.md §3): ZeroMQ drops
  // the connection as soon as the frame's length is read. The option is fixed
  // when the socket binds or connects, so it is the protocol's bound, not the
  // agreed interface size (the codec checks that).
  socket_.set(zmq::sockopt::maxmsgsize, static_cast<int64_t>(proto::kMaxFrameBytes));
  std::string address = monitor_address(this);
  // ACCEPTED and DISCONNECTED carry the connection's file descriptor: the fluid
  // tells its peer's connection from any other by it (peer_disconnected()).
  if (zmq_socket_monitor(socket_.handle(), address.c_str(), ZMQ_EVENT_ACCEPTED | ZMQ_EVENT_DISCONNECTED) != 0)
    throw CouplingError(ErrorCode::BadMessage, "cannot monitor the coupling socket");
  monitor_ = zmq::socket_t(context_, zmq::socket_type::pair);
  monitor_.connect(address);
  if (!options_.secret_key.empty()) {
    if (!zmq_has("curve"))
      throw CouplingError(ErrorCode::PeerLost, "CURVE keys given, but this libzmq has no CURVE support");
    if (options_.role == Role::Fluid) {
      start_zap_handler();  // before bind: ZeroMQ asks it about every connection
      socket_.set(zmq::sockopt::curve_server, 1);
      socket_.set(zmq::sockopt::zap_domain, "cosim");
    } else {
      socket_.set(zmq::sockopt::curve_serverkey, options_.peer_key);
      socket_.set(zmq::sockopt::curve_publickey, options_.public_key);
    }
    socket_.set(zmq::sockopt::curve_secretkey, options_.secret_key);
  }
  try {
    if (options_.role == Role::Fluid) socket_.bind(options_.endpoint);
    else
      socket_.connect(options_.endpoint);
  } catch (const zmq::error_t& e) {
    throw CouplingError(ErrorCode::PeerLost, std::string("cannot ") +
                                                 (options_.role == Role::Fluid ? "bind " : "connect to ") +
                                                 options_.endpoint + ": " + e.what());
  }
}

// The ZAP handler (ZeroMQ RFC 27) of the fluid's CURVE server: admits the
// connection whose client key is the structure's, refuses every other (the
// stranger's connection is closed before it can send a message).
void Participant::start_zap_handler() {
  std::uint8_t expected[32];
  if (options_.peer_key.size() != 40 || !zmq_z85_decode(expected, options_.peer_key.c_str()))
    throw CouplingError(ErrorCode::BadToken, "the peer's CURVE key is not 40 Z85 characters");
  zmq::socket_t handler(context_, zmq::socket_type::rep);
  handler.set(zmq::sockopt::linger, 0);
  handler.bind("inproc://zeromq.zap.01");
  std::vector<std::uint8_t> key(expected, expected + 32);
  zap_thread_ = std::thread([this, key, handler = std::move(handler)]() mutable {
    zmq::pollitem_t item{handler.handle(), 0, ZMQ_POLLIN, 0};
    while (!zap_stop_) {
      try {
        if (zmq::poll(&item, 1, std::chrono::milliseconds(100)) <= 0) continue;
        std::vector<zmq::message_t> request;
        (void)zmq::recv_multipart(handler, std::back_inserter(request));
        // version, request id, domain, address, routing id, mechanism, credentials...
        const bool admitted = request.size() >= 7 && request[5].to_string() == "CURVE" && request[6].size() == 32 &&
                              std::memcmp(request[6].data(), key.data(), 32) == 0;
        std::vector<zmq::message_t> reply;
        reply.emplace_back(std::string("1.0"));
        reply.emplace_back(request.size() > 1 ? request[1].to_string() : std::string());
        reply.emplace_back(std::string(admitted ? "200" : "400"));
        reply.emplace_back(std::string(admitted ? "OK" : "not this run's structure"));
        reply.emplace_back(std::string());
        reply.emplace_back(std::string());
        zmq::send_multipart(handler, reply);
      } catch (const zmq::error_t&) {
        if (zap_stop_) break;
      }
    }
    handler.close();
  });
}

void curve_keys_from_environment(ParticipantOptions& o) {
  const char* secret = std::getenv("COSIM_CURVE_SECRET_KEY");
  const char* own = std::getenv("COSIM_CURVE_PUBLIC_KEY");
  const char* peer = std::getenv("COSIM_CURVE_PEER_KEY");
  const int given = (secret && *secret) + (own && *own) + (peer && *peer);
  if (given == 0) return;
  if (given != 3)
    throw CouplingError(ErrorCode::BadToken,
                        "CURVE needs COSIM_CURVE_SECRET_KEY, COSIM_CURVE_PUBLIC_KEY and "
                        "COSIM_CURVE_PEER_KEY, not some of them");
  for (const char* k : {secret, own, peer})
    if (std::strlen(k) != 40) throw CouplingError(ErrorCode::BadToken, "a COSIM_CURVE_* key is not 40 Z85 characters");
  o.secret_key = secret, o.public_key = own, o.peer_key = peer;
}

Participant::~Participant() {
  zap_stop_ = true;
  if (zap_thread_.joinable()) zap_thread_.join();
  zmq_socket_monitor(socket_.handle(), nullptr, 0);
  monitor_.close();
  socket_.close();
}

void Participant::fail(ErrorCode code, const std::string& text) {
  send_error(code, text);
  throw CouplingError(code, text);
}

void Participant::send_error(ErrorCode code, const std::string& text) noexcept {
  try {
    Message m;
    // Before the handshake completes, the fluid's refusal is a REJECT.
    m.type = !connected_ && options_.role == Role::Fluid ? MessageType::Reject : MessageType::Error;
    m.code = code;
    m.text = text;
    m.version = version_;
    auto frames = proto::encode(m);
    zmq::send_multipart(socket_, frames, zmq::send_flags::dontwait);
    // Best effort: a live peer's connection takes it at once; a lost peer's
    // never will, and this side must not wait a second for it as it closes.
    socket_.set(zmq::sockopt::linger, 100);
  } catch (...) {}
}

// Sends without blocking; while the peer cannot take the message, waits in
// slices of at most 100 ms, watching for the peer's disconnection (a PAIR
// socket without a peer would otherwise block until the timeout), a signal and
// the timeout.
void Participant::send(Message m) {
  m.version = version_;
  auto frames = proto::encode(m);
  using clock = std::chrono::steady_clock;
  auto deadline = clock::now() + std::chrono::duration<double>(options_.timeout);
  zmq::pollitem_t items[] = {{socket_.handle(), 0, ZMQ_POLLOUT, 0}};
  for (;;) {
    try {
      if (zmq::send_multipart(socket_, frames, zmq::send_flags::dontwait)) return;
    } catch (const zmq::error_t& e) {
      if (e.num() != EINTR)
        throw CouplingError(ErrorCode::PeerLost, std::string("sending ") + proto::to_string(m.type) + ": " + e.what());
    }
    if (interrupted()) fail(ErrorCode::Interrupted, "stopped by signal");
    if (peer_disconnected() && connected_)
      throw CouplingError(ErrorCode::PeerLost,
                          peer_name_ + " closed the connection while this side sent " + proto::to_string(m.type));
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now()).count();
    if (left <= 0)
      throw CouplingError(ErrorCode::Timeout, std::string("could not send ") + proto::to_string(m.type) + " within " +
                                                  format_seconds(options_.timeout));
    try {
      zmq::poll(items, 1, std::chrono::milliseconds(std::clamp<long>(left, 1, 100)));
    } catch (const zmq::error_t& e) {
      if (e.num() != EINTR) throw CouplingError(ErrorCode::PeerLost, std::string("poll: ") + e.what());
    }
  }
}

// Drains the monitor; true when it reported that the peer's connection closed.
// The structure has one connection, the one it made. The fluid's bound socket
// accepts any process that can reach the endpoint (a port scan, a stray
// client): only the connection its HELLO came in on is the peer's, and only its
// DISCONNECTED counts. Events arrive in order, so a stranger's earlier
// connection that had the same descriptor is followed by the peer's ACCEPTED.
bool Participant::peer_disconnected() {
  zmq::message_t event;
  while (monitor_.recv(event, zmq::recv_flags::dontwait)) {
    if (event.size() >= 6) {
      std::uint16_t id;
      std::uint32_t fd;
      std::memcpy(&id, event.data(), sizeof id);
      std::memcpy(&fd, static_cast<const char*>(event.data()) + 2, sizeof fd);
      const bool peers = options_.role == Role::Structure || static_cast<int>(fd) == peer_fd_;
      if (peers && id == ZMQ_EVENT_DISCONNECTED) peer_lost_ = true;
      if (peers && id == ZMQ_EVENT_ACCEPTED) peer_lost_ = false;
    }
    zmq::message_t address;
    if (event.more()) (void)monitor_.recv(address, zmq::recv_flags::dontwait);
  }
  return peer_lost_;
}

// Polls without blocking for at most `seconds`, yielding the core between
// polls (so that the I/O threads and any other job run); returns early on a
// message or a signal. The blocking wait that follows then finds it at once.
void Participant::spin_until_readable(zmq::pollitem_t& item, double seconds) {
  if (!(seconds > 0)) return;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until && !interrupted()) {
    try {
      zmq::poll(&item, 1, std::chrono::milliseconds(0));
    } catch (const zmq::error_t&) {
      return;  // the blocking loop reports it
    }
    if (item.revents & ZMQ_POLLIN) return;
    std::this_thread::yield();
  }
}

Message Participant::receive_any(double timeout, const Describe& what) {
  using clock = std::chrono::steady_clock;
  auto deadline = clock::now() + std::chrono::duration<double>(timeout);
  // Only the data socket is polled (the common case, a reply on its way, costs
  // one poll); the monitor is looked at between slices of at most 100 ms.
  zmq::pollitem_t items[] = {{socket_.handle(), 0, ZMQ_POLLIN, 0}};
  spin_until_readable(items[0], std::min(options_.spin_wait, timeout));
  for (;;) {
    if (interrupted()) fail(ErrorCode::Interrupted, "stopped by signal while waiting for " + what());
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now()).count();
    try {
      zmq::poll(items, 1, std::chrono::milliseconds(std::clamp<long>(left, 0, 100)));
    } catch (const zmq::error_t& e) {
      if (e.num() != EINTR) throw CouplingError(ErrorCode::PeerLost, std::string("poll: ") + e.what());
      continue;
    }
    if (items[0].revents & ZMQ_POLLIN) {
      std::vector<zmq::message_t> frames;
      (void)zmq::recv_multipart(socket_, std::back_inserter(frames));
      // The connection of the first message (the HELLO) is the peer's.
      if (!connected_ && !frames.empty()) peer_fd_ = frames[0].get(ZMQ_SRCFD);
      proto::Decoded d = proto::decode(frames);
      if (!d.ok())
        fail(d.error.code,
             "malformed message from " + peer_name_ + " while waiting for " + what() + ": " + d.error.text);
      if (d.message->type == MessageType::Error)
        throw CouplingError(d.message->code, peer_name_ + " stopped: " + d.message->text, true);
      if (connected_ && d.message->version != version_)
        fail(ErrorCode::VersionMismatch, std::string(proto::to_string(d.message->type)) + " has version " +
                                             std::to_string(d.message->version) + ", the handshake agreed " +
                                             std::to_string(version_));
      return std::move(*d.message);
    }
    if (peer_disconnected() && connected_)
      throw CouplingError(ErrorCode::PeerLost, peer_name_ + " closed the connection while this side waited for " +
                                                   what() + " (or sent a frame larger than the protocol's " +
                                                   std::to_string(proto::kMaxFrameBytes) + " bytes)");
    if (left <= 0)
      fail(ErrorCode::Timeout, "no " + what() + " from " + peer_name_ + " within " + format_seconds(timeout));
  }
}

Message Participant::receive(std::initializer_list<MessageType> allowed, const std::string& what) {
  return receive_checked(allowed, [&] { return what; });
}

Message Participant::receive(std::initializer_list<MessageType> allowed, const Describe& what) {
  return receive_checked(allowed, what);
}

Message Participant::receive_checked(std::initializer_list<MessageType> allowed, const Describe& what) {
  Message m = receive_any(connected_ ? options_.timeout : options_.handshake_timeout, what);
  if (std::find(allowed.begin(), allowed.end(), m.type) == allowed.end())
    fail(ErrorCode::UnexpectedType, "expected " + what() + ", received " + proto::to_string(m.type));
  if ((m.type == MessageType::Loads || m.type == MessageType::State) && m.count != size_)
    fail(ErrorCode::SizeMismatch, std::string(proto::to_string(m.type)) + " step " + std::to_string(m.step) +
                                      " carries " + std::to_string(m.count) + " nodes, the handshake agreed " +
                                      std::to_string(size_));
  return m;
}

Message Participant::receive_step(std::initializer_list<MessageType> allowed, long step, double t, double dt) {
  auto what = [&] {
    std::string text;
    for (MessageType type : allowed) text += (text.empty() ? "" : " or ") + std::string(proto::to_string(type));
    return text + " of step " + std::to_string(step);
  };
  Message m = receive_checked(allowed, what);
  if (m.step != step)
    fail(ErrorCode::StepMismatch, std::string(proto::to_string(m.type)) + " has step " + std::to_string(m.step) +
                                      ", expected " + std::to_string(step));
  auto mismatch = [&](const char* name, double got, double expected) {
    std::ostringstream detail;
    detail.precision(17);
    detail << proto::to_string(m.type) << " step " << step << " has " << name << " = " << got << " s, expected "
           << expected << " s";
    fail(ErrorCode::TimeMismatch, detail.str());
  };
  if (!same_time(m.t, t)) mismatch("t", m.t, t);
  if (m.type != MessageType::Bye && dt >= 0 && !same_time(m.dt, dt)) mismatch("dt", m.dt, dt);
  return m;
}

}  // namespace cosim
