// Progress reports from a participant to the launcher: small JSON messages on a
// ZeroMQ PUSH socket to the endpoint in COSIM_PROGRESS (unset: no reports).
// Sends never block and are throttled, so they cost nothing in the step loop;
// the final status (run_status.hpp) is sent once, waiting up to a second for
// the launcher to take it.
#pragma once

#include "cosim/coupler/adapters.hpp"

#include <nlohmann/json.hpp>
#include <zmq.hpp>

#include <chrono>
#include <memory>
#include <string>

namespace cosim {

class ProgressReporter {
 public:
  ProgressReporter(const std::string& role, double t_end);
  // Sends {"role","step","t","dt","t_end","values"} if 0.2 s passed since the last.
  void report(long step, double t, double dt, const ProgressValues& values, bool force = false);
  // The last message: how this participant ended.
  void final_status(const nlohmann::json& status);

 private:
  std::string role_;
  double t_end_;
  std::unique_ptr<zmq::context_t> context_;
  std::unique_ptr<zmq::socket_t> socket_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace cosim
