// The handshake (proto/PROTOCOL.md §4): the structure offers
// HELLO (protocol version, scheme, role, run token, its name, the interface
// size); the fluid checks each and answers ACCEPT in the structure's version,
// or REJECT with the code of the first check that failed. A version, scheme,
// role, token, size or restart-step mismatch ends the run here, not at step 1000. Part of
// Participant (participant.hpp); its receiving and timeouts are participant.cpp's.
#include "cosim/coupler/participant.hpp"

#include <string>

namespace cosim {

using proto::ErrorCode;
using proto::Message;
using proto::MessageType;

long Participant::handshake(long interface_size, SchemeKind scheme, long restart_step) {
  const std::string own_role = to_string(options_.role);
  const std::string peer_role = options_.role == Role::Fluid ? "structure" : "fluid";
  const int needed = scheme == SchemeKind::Explicit ? 1 : 2;
  if (options_.role == Role::Structure) {
    version_ = needed;
    Message hello;
    hello.type = MessageType::Hello;
    hello.scheme = to_string(scheme);
    hello.role = own_role;
    hello.token = options_.token;
    hello.name = options_.name;
    hello.count = interface_size;
    if (restart_step >= 0) hello.restart_step = restart_step;
    send(hello);
    Message reply = receive_any(options_.handshake_timeout, [] { return std::string("ACCEPT"); });
    if (reply.type == MessageType::Reject)
      throw CouplingError(reply.code, "the fluid refused the handshake: " + reply.text, true);
    size_ = interface_size;
    if (reply.type != MessageType::Accept)
      fail(ErrorCode::UnexpectedType, std::string("expected ACCEPT, received ") + proto::to_string(reply.type));
    peer_name_ = reply.name;
    if (reply.version != version_)
      fail(ErrorCode::VersionMismatch,
           "ACCEPT of version " + std::to_string(reply.version) + " for HELLO of version " + std::to_string(version_));
    if (reply.role != peer_role) fail(ErrorCode::RoleMismatch, "peer accepted as '" + reply.role + "'");
    if (reply.count != interface_size)
      fail(ErrorCode::SizeMismatch,
           "ACCEPT for " + std::to_string(reply.count) + " nodes, offered " + std::to_string(interface_size));
  } else {
    Message hello;
    auto reject = [&](ErrorCode code, const std::string& text) {
      Message r;
      r.type = MessageType::Reject;
      r.code = code;
      r.text = text;
      send(r);
      throw CouplingError(code, "refused the structure's handshake: " + text);
    };
    hello = receive_any(options_.handshake_timeout, [] { return std::string("HELLO"); });
    version_ = hello.version;  // answer in the peer's version, which it can read
    if (hello.type != MessageType::Hello)
      reject(ErrorCode::UnexpectedType, std::string("expected HELLO, received ") + proto::to_string(hello.type));
    peer_name_ = hello.name;
    if (hello.token != options_.token) reject(ErrorCode::BadToken, "wrong run token from '" + hello.name + "'");
    if (hello.role != peer_role) reject(ErrorCode::RoleMismatch, "peer claims role '" + hello.role + "'");
    const std::string peer_scheme = hello.version >= 2 ? hello.scheme : to_string(SchemeKind::Explicit);
    if (scheme_kind_of(peer_scheme) != scheme)
      reject(hello.version < needed ? ErrorCode::VersionMismatch : ErrorCode::SchemeMismatch,
             "this side couples with the " + std::string(to_string(scheme)) + " scheme (protocol version " +
                 std::to_string(needed) + "), the structure offered " + peer_scheme + " (version " +
                 std::to_string(hello.version) + ")");
    if (hello.count < 2 || (interface_size > 0 && hello.count != interface_size))
      reject(ErrorCode::SizeMismatch,
             "interface of " + std::to_string(hello.count) + " nodes" +
                 (interface_size > 0 ? ", expected " + std::to_string(interface_size) : std::string(", needs >= 2")));
    const long peer_restart = hello.restart_step.value_or(-1);
    auto restart_text = [](long step) {
      return step >= 0 ? "restarts from the checkpoint of step " + std::to_string(step) : std::string("starts anew");
    };
    if (peer_restart != restart_step)
      reject(ErrorCode::RestartMismatch,
             "the structure " + restart_text(peer_restart) + ", this side " + restart_text(restart_step));
    size_ = hello.count;
    Message accept;
    accept.type = MessageType::Accept;
    accept.role = own_role;
    accept.name = options_.name;
    accept.count = size_;
    accept.scheme = to_string(scheme);
    send(accept);
  }
  connected_ = true;
  return size_;
}

}  // namespace cosim
