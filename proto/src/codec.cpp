#include "cosim/proto/codec.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "the wire format is little-endian float64; this codec assumes a little-endian host"
#endif

namespace cosim::proto {
namespace {

using nlohmann::json;

const char* const kStateScalars[] = {"payload_position", "payload_velocity", "payload_force"};

bool parse_type(const std::string& s, MessageType& t) {
  for (MessageType c : {MessageType::Hello, MessageType::Accept, MessageType::Reject, MessageType::Loads,
                        MessageType::State, MessageType::Bye, MessageType::Error})
    if (s == to_string(c)) return t = c, true;
  return false;
}

struct Fail {
  ErrorCode code;
  std::string text;
};

const json& field(const json& h, const char* key) {
  auto it = h.find(key);
  if (it == h.end()) throw Fail{ErrorCode::BadMessage, std::string("header has no '") + key + "'"};
  return *it;
}

long integer_field(const json& h, const char* key, long min) {
  const json& j = field(h, key);
  if (!j.is_number_integer()) throw Fail{ErrorCode::BadMessage, std::string("'") + key + "' is not an integer"};
  long v = j.get<long>();
  if (v < min) throw Fail{ErrorCode::BadMessage, std::string("'") + key + "' is " + std::to_string(v)};
  return v;
}

double number_field(const json& h, const char* key) {
  const json& j = field(h, key);
  if (j.is_null()) throw Fail{ErrorCode::NonFinite, std::string("'") + key + "' is null (non-finite)"};
  if (!j.is_number()) throw Fail{ErrorCode::BadMessage, std::string("'") + key + "' is not a number"};
  double v = j.get<double>();
  if (!std::isfinite(v)) throw Fail{ErrorCode::NonFinite, std::string("'") + key + "' is not finite"};
  return v;
}

std::string string_field(const json& h, const char* key) {
  const json& j = field(h, key);
  if (!j.is_string()) throw Fail{ErrorCode::BadMessage, std::string("'") + key + "' is not a string"};
  return j.get<std::string>();
}

// The interface size: bounded, so that 8 x count neither overflows nor asks
// for more memory than any interface needs.
long count_field(const json& h, long min) {
  long v = integer_field(h, "count", min);
  if (v > kMaxInterfaceSize)
    throw Fail{ErrorCode::BadMessage, "'count' is " + std::to_string(v) + ", more than the protocol's limit of " +
                                          std::to_string(kMaxInterfaceSize) + " nodes"};
  return v;
}

bool has_time_fields(MessageType t) {
  return t == MessageType::Loads || t == MessageType::State || t == MessageType::Bye;
}

Message decode_or_throw(const std::vector<zmq::message_t>& frames) {
  if (frames.empty()) throw Fail{ErrorCode::BadMessage, "no frames"};
  if (frames[0].size() > static_cast<std::size_t>(kMaxHeaderBytes))
    throw Fail{ErrorCode::BadMessage, "header of " + std::to_string(frames[0].size()) +
                                          " bytes, more than the limit of " + std::to_string(kMaxHeaderBytes)};
  json h;
  try {
    h = json::parse(static_cast<const char*>(frames[0].data()),
                    static_cast<const char*>(frames[0].data()) + frames[0].size());
  } catch (const json::parse_error& e) {
    throw Fail{ErrorCode::BadMessage, std::string("header is not JSON: ") + e.what()};
  }
  if (!h.is_object()) throw Fail{ErrorCode::BadMessage, "header is not a JSON object"};
  Message m;
  std::string type = string_field(h, "type");
  if (!parse_type(type, m.type)) throw Fail{ErrorCode::BadMessage, "unknown message type '" + type + "'"};
  m.version = static_cast<int>(integer_field(h, "version", 0));
  if (!supported_version(m.version))
    throw Fail{ErrorCode::VersionMismatch, "protocol version " + std::to_string(m.version) + ", this side speaks " +
                                               std::to_string(kMinVersion) + " to " + std::to_string(kVersion)};

  if (has_time_fields(m.type)) {
    m.step = integer_field(h, "step", 0);
    m.t = number_field(h, "t");
    m.dt = number_field(h, "dt");
    if (m.dt < 0) throw Fail{ErrorCode::BadMessage, "'dt' is negative"};
  }
  switch (m.type) {
    case MessageType::Hello:
      m.token = string_field(h, "token");
      if (h.contains("restart_step")) m.restart_step = integer_field(h, "restart_step", 0);
      [[fallthrough]];
    case MessageType::Accept:
      m.role = string_field(h, "role");
      m.name = string_field(h, "name");
      m.count = count_field(h, 0);
      if (m.version >= 2) m.scheme = string_field(h, "scheme");
      break;
    case MessageType::Reject:
    case MessageType::Error: {
      std::string code = string_field(h, "code");
      if (!parse_error_code(code, m.code)) m.code = ErrorCode::BadMessage;  // unknown codes are kept as text
      m.text = string_field(h, "text");
      if (m.code == ErrorCode::BadMessage && code != "BAD_MESSAGE") m.text = code + ": " + m.text;
      break;
    }
    case MessageType::Loads:
    case MessageType::State:
      m.count = count_field(h, 1);
      break;
    case MessageType::Bye:
      m.count = h.contains("count") ? count_field(h, 0) : 0;
      break;
  }

  std::vector<std::string> names;
  if (h.contains("arrays")) {
    const json& a = h["arrays"];
    if (!a.is_array()) throw Fail{ErrorCode::BadMessage, "'arrays' is not a list"};
    for (const auto& n : a) {
      if (!n.is_string()) throw Fail{ErrorCode::BadMessage, "'arrays' holds a non-string"};
      names.push_back(n.get<std::string>());
    }
  }
  if (std::set<std::string>(names.begin(), names.end()).size() != names.size())
    throw Fail{ErrorCode::BadMessage, "'arrays' names an array twice"};
  if (frames.size() != names.size() + 1)
    throw Fail{ErrorCode::BadMessage, "header names " + std::to_string(names.size()) + " arrays but " +
                                          std::to_string(frames.size() - 1) + " array frames follow"};
  for (const auto& required : required_arrays(m.type))
    if (std::find(names.begin(), names.end(), required) == names.end())
      throw Fail{ErrorCode::BadMessage, std::string(to_string(m.type)) + " lacks array '" + required + "'"};
  for (std::size_t k = 0; k < names.size(); ++k) {
    const zmq::message_t& f = frames[k + 1];
    if (f.size() != static_cast<std::size_t>(m.count) * sizeof(double))
      throw Fail{ErrorCode::BadMessage, "array '" + names[k] + "' has " + std::to_string(f.size()) + " bytes, count " +
                                            std::to_string(m.count) + " needs " +
                                            std::to_string(m.count * sizeof(double))};
    std::vector<double> values(static_cast<std::size_t>(m.count));
    if (!values.empty()) std::memcpy(values.data(), f.data(), f.size());
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!std::isfinite(values[i]))
        throw Fail{ErrorCode::NonFinite, "array '" + names[k] + "' element " + std::to_string(i) + " is not finite"};
    m.arrays.emplace_back(names[k], std::move(values));
  }

  if (h.contains("scalars")) {
    const json& s = h["scalars"];
    if (!s.is_object()) throw Fail{ErrorCode::BadMessage, "'scalars' is not an object"};
    for (auto it = s.begin(); it != s.end(); ++it) {
      if (it->is_null()) throw Fail{ErrorCode::NonFinite, "scalar '" + it.key() + "' is null (non-finite)"};
      if (!it->is_number()) throw Fail{ErrorCode::BadMessage, "scalar '" + it.key() + "' is not a number"};
      m.scalars[it.key()] = it->get<double>();
    }
  }
  if (m.version >= 2 && (m.type == MessageType::Loads || m.type == MessageType::State) && h.contains("iteration"))
    m.iteration = integer_field(h, "iteration", 0);
  if (m.version >= 2 && (m.type == MessageType::Loads || m.type == MessageType::Bye) && h.contains("decision")) {
    m.decision = string_field(h, "decision");
    if (m.decision != "CONTINUE" && m.decision != "CONVERGED")
      throw Fail{ErrorCode::BadMessage, "'decision' is '" + m.decision + "', not CONTINUE or CONVERGED"};
  }
  if (m.type == MessageType::State)
    for (const char* key : kStateScalars)
      if (!m.scalars.count(key)) throw Fail{ErrorCode::BadMessage, std::string("STATE lacks scalar '") + key + "'"};
  return m;
}

}  // namespace

std::vector<zmq::message_t> encode(const Message& m) {
  json h = {{"type", to_string(m.type)}, {"version", m.version}};
  if (has_time_fields(m.type)) {
    h["step"] = m.step;
    h["t"] = m.t;
    h["dt"] = m.dt;
  }
  switch (m.type) {
    case MessageType::Hello:
      h["token"] = m.token;
      if (m.restart_step) h["restart_step"] = *m.restart_step;
      [[fallthrough]];
    case MessageType::Accept:
      h["role"] = m.role;
      h["name"] = m.name;
      h["count"] = m.count;
      if (m.version >= 2) h["scheme"] = m.scheme;
      break;
    case MessageType::Reject:
    case MessageType::Error:
      h["code"] = to_string(m.code);
      h["text"] = m.text;
      break;
    case MessageType::Loads:
    case MessageType::State:
    case MessageType::Bye:
      h["count"] = m.count;
      break;
  }
  if (!m.arrays.empty()) {
    json names = json::array();
    for (const auto& a : m.arrays) names.push_back(a.first);
    h["arrays"] = names;
  }
  if (!m.scalars.empty()) h["scalars"] = m.scalars;
  if (m.version >= 2 && m.iteration) h["iteration"] = *m.iteration;
  if (m.version >= 2 && !m.decision.empty()) h["decision"] = m.decision;
  std::vector<zmq::message_t> frames;
  frames.reserve(1 + m.arrays.size());
  std::string header = h.dump();
  frames.emplace_back(header.data(), header.size());
  for (const auto& a : m.arrays) frames.emplace_back(a.second.data(), a.second.size() * sizeof(double));
  return frames;
}

Decoded decode(const std::vector<zmq::message_t>& frames) {
  Decoded d;
  try {
    d.message = decode_or_throw(frames);
  } catch (const Fail& f) {
    d.error = {f.code, f.text};
  } catch (const nlohmann::json::exception& e) {
    d.error = {ErrorCode::BadMessage, e.what()};
  }
  return d;
}

}  // namespace cosim::proto
