// What the coupler's tests share: the options of an in-process pair of
// participants, and run settings.
#pragma once

#include "cosim/common/config.hpp"
#include "cosim/common/run_settings.hpp"
#include "cosim/coupler/participant.hpp"

#include <string>

namespace cosim::test_support {

inline ParticipantOptions participant_options(Role role, const std::string& endpoint,
                                              const std::string& token = "t0k3n", double timeout_s = 1.0) {
  ParticipantOptions o;
  o.role = role;
  o.endpoint = endpoint;
  o.token = token;
  o.name = role == Role::Fluid ? "test-fluid" : "test-structure";
  o.timeout = timeout_s;
  o.handshake_timeout = timeout_s;
  return o;
}

inline RunSettings run_settings(double t_end, double dt_max) {
  RunSettings r;
  r.t_end = t_end;
  r.dt_max = dt_max;
  return r;
}

// The JSON path a ConfigError from parse(text) names, or "(no error)".
template <class Parse>
std::string config_error_path(Parse parse, const std::string& text) {
  try {
    parse(text);
  } catch (const ConfigError& e) {
    return e.path();
  }
  return "(no error)";
}

}  // namespace cosim::test_support
