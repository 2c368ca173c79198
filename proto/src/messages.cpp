#include "cosim/proto/messages.hpp"

#include <stdexcept>

namespace cosim::proto {

const char* to_string(MessageType t) {
  switch (t) {
    case MessageType::Hello:
      return "HELLO";
    case MessageType::Accept:
      return "ACCEPT";
    case MessageType::Reject:
      return "REJECT";
    case MessageType::Loads:
      return "LOADS";
    case MessageType::State:
      return "STATE";
    case MessageType::Bye:
      return "BYE";
    case MessageType::Error:
      return "ERROR";
  }
  return "?";
}

namespace {
const std::pair<ErrorCode, const char*> kCodes[] = {
    {ErrorCode::BadMessage, "BAD_MESSAGE"},
    {ErrorCode::NonFinite, "NON_FINITE"},
    {ErrorCode::VersionMismatch, "VERSION_MISMATCH"},
    {ErrorCode::BadToken, "BAD_TOKEN"},
    {ErrorCode::RoleMismatch, "ROLE_MISMATCH"},
    {ErrorCode::SizeMismatch, "SIZE_MISMATCH"},
    {ErrorCode::UnexpectedType, "UNEXPECTED_TYPE"},
    {ErrorCode::StepMismatch, "STEP_MISMATCH"},
    {ErrorCode::TimeMismatch, "TIME_MISMATCH"},
    {ErrorCode::Timeout, "TIMEOUT"},
    {ErrorCode::PeerLost, "PEER_LOST"},
    {ErrorCode::Interrupted, "INTERRUPTED"},
    {ErrorCode::SolverFailure, "SOLVER_FAILURE"},
    {ErrorCode::SchemeMismatch, "SCHEME_MISMATCH"},
    {ErrorCode::RestartMismatch, "RESTART_MISMATCH"},
};
}  // namespace

bool supported_version(int v) { return v >= kMinVersion && v <= kVersion; }

const char* to_string(ErrorCode c) {
  for (const auto& [code, name] : kCodes)
    if (code == c) return name;
  return "?";
}

bool parse_error_code(const std::string& text, ErrorCode& out) {
  for (const auto& [code, name] : kCodes)
    if (text == name) return out = code, true;
  return false;
}

const std::vector<double>* Message::find_array(const std::string& name) const {
  for (const auto& [n, values] : arrays)
    if (n == name) return &values;
  return nullptr;
}

const std::vector<double>& Message::array(const std::string& name) const {
  if (const auto* a = find_array(name)) return *a;
  throw std::out_of_range(std::string(to_string(type)) + " has no array '" + name + "'");
}

void Message::add_array(const std::string& name, std::vector<double> values) {
  arrays.emplace_back(name, std::move(values));
}

const std::vector<std::string>& required_arrays(MessageType t) {
  static const std::vector<std::string> none, loads{"dp"}, state{"x", "y", "u", "v"};
  return t == MessageType::Loads ? loads : t == MessageType::State ? state : none;
}

}  // namespace cosim::proto
