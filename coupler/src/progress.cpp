#include "cosim/coupler/progress.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>

namespace cosim {

ProgressReporter::ProgressReporter(const std::string& role, double t_end) : role_(role), t_end_(t_end) {
  const char* endpoint = std::getenv("COSIM_PROGRESS");
  if (!endpoint || !*endpoint) return;
  context_ = std::make_unique<zmq::context_t>(1);
  socket_ = std::make_unique<zmq::socket_t>(*context_, zmq::socket_type::push);
  socket_->set(zmq::sockopt::linger, 0);
  socket_->set(zmq::sockopt::sndhwm, 4);
  socket_->connect(endpoint);
}

void ProgressReporter::report(long step, double t, double dt, const ProgressValues& values, bool force) {
  if (!socket_) return;
  auto now = std::chrono::steady_clock::now();
  if (!force && now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  nlohmann::json j = {{"role", role_}, {"step", step}, {"t", t}, {"dt", dt}, {"t_end", t_end_}, {"values", values}};
  std::string text = j.dump();
  try {
    (void)socket_->send(zmq::buffer(text), zmq::send_flags::dontwait);
  } catch (const zmq::error_t&) {}
}

void ProgressReporter::final_status(const nlohmann::json& status) {
  if (!socket_) return;
  std::string text = status.dump();
  try {
    // Delivered before the process exits: wait for the launcher, but not forever.
    socket_->set(zmq::sockopt::sndtimeo, 1000);
    socket_->set(zmq::sockopt::linger, 1000);
    (void)socket_->send(zmq::buffer(text), zmq::send_flags::none);
  } catch (const zmq::error_t&) {}
}

}  // namespace cosim
