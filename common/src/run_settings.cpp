#include "cosim/common/run_settings.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cosim {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace

RunSettings RunSettings::parse(const Config& run) {
  RunSettings s;
  s.t_start = run.real_or("t_start_s", 0.0);
  s.t_end = run.real("t_end_s");
  if (s.t_end <= s.t_start) throw run.error("t_end_s", "must be greater than run.t_start_s");
  s.dt_max = run.real("dt_max_s", Bounds::positive());
  const double length = s.t_end - s.t_start;
  // A step longer than the run says nothing about the run's resolution: a
  // 1e300 s cap would let a stub cross the whole run in one step.
  if (s.dt_max > length)
    throw run.error("dt_max_s", "value " + number(s.dt_max) +
                                    " is longer than the run, run.t_end_s - run.t_start_s = " + number(length) + " s");
  // Both sides compare times to 1e-9 relative (PROTOCOL.md §6): a step below
  // that no longer tells one step's time from the next (t + dt == t at worst).
  const double t_scale = std::max(std::abs(s.t_start), std::abs(s.t_end));
  if (s.dt_max < kMinRelativeStep * t_scale)
    throw run.error("dt_max_s", "value " + number(s.dt_max) + " s does not advance the time at t = " + number(t_scale) +
                                    " s: a step must be at least " + number(kMinRelativeStep) +
                                    " x max(|run.t_start_s|, |run.t_end_s|) = " + number(kMinRelativeStep * t_scale) +
                                    " s");
  if (length / s.dt_max > kMaxSteps)
    throw run.error("dt_max_s", "the run needs at least (run.t_end_s - run.t_start_s) / run.dt_max_s = " +
                                    number(length / s.dt_max) + " steps, more than the limit " + number(kMaxSteps));
  s.record_every = static_cast<int>(run.integer_or("record_every", 1, 1, 1000000));
  s.flush_every = static_cast<int>(run.integer_or("flush_every", 100, 1, 1000000));
  if (run.has("checkpoint_every_s")) {
    s.checkpoint_every = run.real("checkpoint_every_s", Bounds::positive());
    // As for the step: an interval below the time's resolution would ask for a
    // checkpoint at every window.
    if (s.checkpoint_every < kMinRelativeStep * t_scale)
      throw run.error("checkpoint_every_s", "value " + number(s.checkpoint_every) +
                                                " s is below the resolution of the run's time, " +
                                                number(kMinRelativeStep * t_scale) + " s");
  }
  return s;
}

}  // namespace cosim
