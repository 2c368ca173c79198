// The checks of ode_integrator.hpp that every integrator makes.
#include "cosim/structure/ode_integrator.hpp"

#include <sstream>
#include <stdexcept>

namespace cosim::structure {

void check_start(const OdeSystem& system, const std::vector<double>& y0, const std::vector<double>& absolute_tolerance,
                 const std::string& who) {
  if (static_cast<int>(y0.size()) != system.size() || static_cast<int>(absolute_tolerance.size()) != system.size())
    throw std::invalid_argument(who + ": state or tolerance size differs from the system's");
}

void check_end_time(double t, double t_end, long step, const std::string& who, const std::string& flag) {
  if (t_end > t) return;
  std::ostringstream o;
  o << who << ": step " << step << ": end time " << t_end << " s is not after the current time " << t << " s";
  throw IntegratorError(o.str(), flag);
}

}  // namespace cosim::structure
