// See divergence_guard.hpp.
#include "cosim/flow/divergence_guard.hpp"

#include <cmath>
#include <sstream>

namespace cosim::flow {

void check_divergence(const FvMesh& m, const std::vector<double>& u, const std::vector<double>& v,
                      const std::vector<double>& p, double max_speed, long step, double time) {
  const double max_speed2 = max_speed * max_speed;
  for (int c = 0; c < m.cells(); ++c) {
    // One comparison per cell in the common case; NaN fails it as well.
    if (u[c] * u[c] + v[c] * v[c] <= max_speed2 && std::isfinite(p[c])) continue;
    bool finite = std::isfinite(u[c]) && std::isfinite(v[c]) && std::isfinite(p[c]);
    int i = c / m.nj, j = c % m.nj;
    std::ostringstream s;
    s << "fluid diverged at step " << step << ", t = " << time << " s, cell (i=" << i << ", j=" << j
      << ") at (r=" << m.xc[c] << " m, y=" << m.yc[c] << " m): u=" << u[c] << " v=" << v[c] << " m/s, p=" << p[c]
      << " Pa" << (finite ? " (speed above the limit of " + std::to_string(max_speed) + " m/s)" : " (not finite)");
    throw DivergenceError(s.str(), step, time, i, j);
  }
}

}  // namespace cosim::flow
