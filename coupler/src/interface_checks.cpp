#include "interface_checks.hpp"

#include "cosim/coupler/participant.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

namespace cosim {

void check_finite(const std::vector<double>& values, const char* what, long step, std::size_t n) {
  if (values.size() != n) {
    std::ostringstream s;
    s << what << " at step " << step << " has " << values.size() << " values, the interface has " << n;
    throw CouplingError(proto::ErrorCode::SolverFailure, s.str());
  }
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i])) {
      std::ostringstream s;
      s << what << " at step " << step << " is not finite at node " << i;
      throw CouplingError(proto::ErrorCode::SolverFailure, s.str());
    }
}

void check_state(const InterfaceState& s, long step, std::size_t n) {
  check_finite(s.x, "structure x", step, n);
  check_finite(s.y, "structure y", step, n);
  check_finite(s.u, "structure u", step, n);
  check_finite(s.v, "structure v", step, n);
  check_finite({s.payload_position, s.payload_velocity, s.payload_force}, "payload state", step, 3);
}

bool same_state(const InterfaceState& a, const InterfaceState& b) {
  auto same = [](double p, double q) {  // the bits, so that -0 differs from 0 and NaN equals itself
    std::uint64_t bp = 0, bq = 0;
    std::memcpy(&bp, &p, sizeof p), std::memcpy(&bq, &q, sizeof q);
    return bp == bq;
  };
  auto same_all = [&](const std::vector<double>& p, const std::vector<double>& q) {
    return p.size() == q.size() && std::equal(p.begin(), p.end(), q.begin(), same);
  };
  return same_all(a.x, b.x) && same_all(a.y, b.y) && same_all(a.u, b.u) && same_all(a.v, b.v) &&
         same(a.payload_position, b.payload_position) && same(a.payload_velocity, b.payload_velocity) &&
         same(a.payload_force, b.payload_force);
}

}  // namespace cosim
