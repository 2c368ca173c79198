// Protocol messages (proto/PROTOCOL.md is the normative description).
//
// A message is a ZeroMQ multipart: frame 0 a JSON header, then one frame per
// array named in the header's "arrays", each `count` little-endian float64.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cosim::proto {

// Version 1: explicit, serial staggered coupling. Version 2 adds implicit
// (sub-iterated) coupling: an iteration index and a decision on LOADS and
// STATE, and the scheme in the handshake. A conversation uses the lowest
// version its scheme needs (explicit: 1), so version-1 peers keep working.
constexpr int kVersion = 2;
constexpr int kMinVersion = 1;
bool supported_version(int v);

// Size limits (PROTOCOL.md §3): an interface of at most kMaxInterfaceSize
// nodes (an array frame of at most 8 MiB), a header of at most kMaxHeaderBytes.
// A receiver refuses any frame larger than kMaxFrameBytes before reading it
// whole (ZMQ_MAXMSGSIZE), and one larger than its agreed size once known.
constexpr long kMaxInterfaceSize = 1L << 20;
constexpr long kMaxHeaderBytes = 1L << 16;
constexpr long kMaxFrameBytes = 8 * kMaxInterfaceSize;

enum class MessageType { Hello, Accept, Reject, Loads, State, Bye, Error };
const char* to_string(MessageType t);

// Error codes carried by REJECT and ERROR, and reported by the codec.
enum class ErrorCode {
  BadMessage,       // malformed: frames, JSON, fields, lengths
  NonFinite,        // NaN or Inf in a number or an array
  VersionMismatch,  // header version is not kVersion
  BadToken,         // HELLO carried a token other than this run's
  RoleMismatch,     // both sides claim the same role
  SizeMismatch,     // count differs from the one agreed at the handshake
  UnexpectedType,   // a valid message of the wrong type for this point
  StepMismatch,     // step index differs from the receiver's
  TimeMismatch,     // t or dt differs from the receiver's
  Timeout,          // no message within the timeout
  PeerLost,         // the peer's connection closed
  Interrupted,      // this side was stopped by a signal
  SolverFailure,    // the solver behind this side failed
  SchemeMismatch,   // the two sides were configured for different coupling schemes
  RestartMismatch,  // the two sides restart from different checkpoints (or one starts anew)
};
const char* to_string(ErrorCode c);
bool parse_error_code(const std::string& text, ErrorCode& out);

struct Message {
  MessageType type = MessageType::Bye;
  int version = kVersion;
  long step = 0;
  double t = 0.0, dt = 0.0;
  long count = 0;
  std::vector<std::pair<std::string, std::vector<double>>> arrays;  // in frame order
  std::map<std::string, double> scalars;
  // HELLO / ACCEPT
  std::string role, token, name;
  // REJECT / ERROR
  ErrorCode code = ErrorCode::BadMessage;
  std::string text;
  // Version 2: implicit coupling. HELLO/ACCEPT carry the scheme; LOADS and
  // STATE the iteration within the step (absent = explicit); LOADS and BYE the
  // decision on the previous iteration ("CONTINUE" / "CONVERGED").
  std::string scheme;
  std::optional<long> iteration;
  std::string decision;
  // HELLO of a restarted run: the step of the checkpoint it continues from
  // (absent: a new run). Older receivers ignore it.
  std::optional<long> restart_step;

  const std::vector<double>* find_array(const std::string& name) const;
  const std::vector<double>& array(const std::string& name) const;  // throws if absent
  void add_array(const std::string& name, std::vector<double> values);
};

// The arrays that LOADS and STATE must carry (extra named arrays are allowed).
const std::vector<std::string>& required_arrays(MessageType t);

}  // namespace cosim::proto
