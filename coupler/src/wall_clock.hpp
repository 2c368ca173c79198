// Wall time of one kind of work (the solver, the coupling), summed over the
// intervals between start() and stop().
#pragma once

#include <chrono>

namespace cosim {

class WallClock {
 public:
  using Clock = std::chrono::steady_clock;
  explicit WallClock(double& total) : total_(total) {}
  void start() { started_ = Clock::now(); }
  void stop() { total_ += seconds_since(started_); }
  static double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

 private:
  double& total_;  // [s]
  Clock::time_point started_{};
};

}  // namespace cosim
