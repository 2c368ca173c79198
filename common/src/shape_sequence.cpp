#include "cosim/common/shape_sequence.hpp"

#include "cosim/common/recorder.hpp"

#include <cmath>
#include <stdexcept>

namespace cosim {

ShapeSequence read_shape_sequence(const std::string& file) {
  ShapeSequence s;
  std::vector<std::size_t> dt, dx, dy;
  s.time = read_dataset(file, "/shapes/time", dt);
  auto x = read_dataset(file, "/shapes/x", dx);
  auto y = read_dataset(file, "/shapes/y", dy);
  if (dt.size() != 1 || s.time.empty()) throw std::runtime_error(file + ": /shapes/time must be a 1-D array");
  if (dx.size() != 2 || dx != dy || dx[0] != s.time.size() || dx[1] < 2)
    throw std::runtime_error(file + ": /shapes/x and /shapes/y must both be (frames, nodes) with frames = " +
                             std::to_string(s.time.size()) + " and nodes >= 2");
  for (std::size_t f = 0; f < s.time.size(); ++f) {
    if (!std::isfinite(s.time[f]) || (f > 0 && s.time[f] <= s.time[f - 1]))
      throw std::runtime_error(file + ": /shapes/time must be finite and strictly increasing (frame " +
                               std::to_string(f) + ")");
    s.x.emplace_back(x.begin() + f * dx[1], x.begin() + (f + 1) * dx[1]);
    s.y.emplace_back(y.begin() + f * dx[1], y.begin() + (f + 1) * dx[1]);
    for (std::size_t i = 0; i < dx[1]; ++i)
      if (!std::isfinite(s.x[f][i]) || !std::isfinite(s.y[f][i]))
        throw std::runtime_error(file + ": non-finite coordinate at frame " + std::to_string(f) + ", node " +
                                 std::to_string(i));
  }
  try {
    std::vector<std::size_t> dp;
    s.payload_position = read_dataset(file, "/shapes/payload_position", dp);
    if (dp.size() != 1 || s.payload_position.size() != s.time.size())
      throw std::runtime_error(file + ": /shapes/payload_position must have one value per frame");
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).find("no dataset") == std::string::npos) throw;
    s.payload_position.clear();
  }
  return s;
}

void write_shape_sequence(const std::string& file, const ShapeSequence& s) {
  Recorder out(file, 1);
  std::size_t n = s.nodes();
  std::vector<double> x, y;
  for (std::size_t f = 0; f < s.frames(); ++f) {
    if (s.x[f].size() != n || s.y[f].size() != n) throw std::invalid_argument("write_shape_sequence: ragged frames");
    x.insert(x.end(), s.x[f].begin(), s.x[f].end());
    y.insert(y.end(), s.y[f].begin(), s.y[f].end());
  }
  out.write_matrix("/shapes/time", "s", s.time, s.frames(), 0);
  out.write_matrix("/shapes/x", "m", x, s.frames(), n, "radial node position, apex first");
  out.write_matrix("/shapes/y", "m", y, s.frames(), n, "axial node position, apex first");
  if (!s.payload_position.empty()) out.write_matrix("/shapes/payload_position", "m", s.payload_position, s.frames(), 0);
}

}  // namespace cosim
