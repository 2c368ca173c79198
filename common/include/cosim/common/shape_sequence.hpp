// A sequence of canopy shapes over time, as read by the prescribed-shape stub
// and the cgrid tool. File format (HDF5):
//   /shapes/time              (frames)          [s], strictly increasing
//   /shapes/x                 (frames, nodes)   [m], radial position, apex first
//   /shapes/y                 (frames, nodes)   [m], axial position
//   /shapes/payload_position  (frames), optional [m]
#pragma once

#include <string>
#include <vector>

namespace cosim {

struct ShapeSequence {
  std::vector<double> time;               // [s]
  std::vector<std::vector<double>> x, y;  // [frame][node] [m]
  std::vector<double> payload_position;   // [m], empty when absent
  std::size_t frames() const { return time.size(); }
  std::size_t nodes() const { return x.empty() ? 0 : x.front().size(); }
};

// Throws std::runtime_error naming the file and dataset on any inconsistency.
ShapeSequence read_shape_sequence(const std::string& file);
void write_shape_sequence(const std::string& file, const ShapeSequence& shapes);

}  // namespace cosim
