// The benchmarks' canopy motion: a shape sequence (configs/shapes/c9_inflation.h5)
// taken linearly in time between its frames, held at its ends.
#pragma once

#include "cosim/common/geometry.hpp"
#include "cosim/common/shape_sequence.hpp"

#include <algorithm>

namespace cosim::bench {

// The midline at time t and, in `payload`, the payload position (0 when the
// sequence has none).
inline Meridian shape_at(const ShapeSequence& s, double t, double& payload) {
  std::size_t f = 0;
  while (f + 2 < s.frames() && s.time[f + 1] <= t) ++f;
  const double w = std::clamp((t - s.time[f]) / (s.time[f + 1] - s.time[f]), 0.0, 1.0);
  Meridian m;
  for (std::size_t n = 0; n < s.nodes(); ++n) {
    m.r.push_back((1 - w) * s.x[f][n] + w * s.x[f + 1][n]);
    m.y.push_back((1 - w) * s.y[f][n] + w * s.y[f + 1][n]);
  }
  payload = s.payload_position.empty() ? 0.0 : (1 - w) * s.payload_position[f] + w * s.payload_position[f + 1];
  return m;
}

}  // namespace cosim::bench
