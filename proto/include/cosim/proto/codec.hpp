// Encoding and validating decoding of protocol messages.
//
// decode() checks everything a receiver can check without its own state:
// frame count, JSON header, known type, version, field types, array lengths
// against "count", finite values, and the arrays each type requires. Checks
// against the receiver's state (step, t, dt, agreed count) are in
// coupler/Participant. Nothing malformed is ever returned as a Message.
#pragma once

#include "cosim/proto/messages.hpp"

#include <zmq.hpp>

#include <optional>
#include <string>
#include <vector>

namespace cosim::proto {

struct DecodeError {
  ErrorCode code;
  std::string text;
};

struct Decoded {
  std::optional<Message> message;
  DecodeError error{ErrorCode::BadMessage, ""};
  bool ok() const { return message.has_value(); }
};

std::vector<zmq::message_t> encode(const Message& m);
Decoded decode(const std::vector<zmq::message_t>& frames);

}  // namespace cosim::proto
