#include "cosim/coupler/time_window.hpp"

#include "cosim/coupler/participant.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace cosim {

bool reached_end(double t, double t_end) { return t >= t_end - 1e-12 * std::max(1.0, std::abs(t_end)); }

double next_time_step(double stable, const RunSettings& run, double t, long step) {
  if (!(stable > 0.0))
    throw CouplingError(proto::ErrorCode::SolverFailure,
                        "fluid stable time step is " + std::to_string(stable) + " s at step " + std::to_string(step));
  double dt = std::min(stable, run.dt_max), left = run.t_end - t;
  if (dt >= left * (1.0 - 1e-9)) dt = left;  // the rounding of t must not split the last step
  else if (dt > 0.5 * left)
    dt = 0.5 * left;
  // A step below the rounding of t would repeat the same time for ever.
  if (!(t + dt > t))
    throw CouplingError(proto::ErrorCode::SolverFailure, "time step " + std::to_string(dt) + " s at step " +
                                                             std::to_string(step) +
                                                             " does not advance t = " + std::to_string(t) + " s");
  return dt;
}

}  // namespace cosim
