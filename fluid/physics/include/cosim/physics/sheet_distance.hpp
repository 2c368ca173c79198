// The distance from points of the meridian half-plane to a sheet: the canopy
// (or any body) as a polyline of nodes, apex to skirt, seen from both sides.
// It is the wall distance d of the turbulence model (spalart_allmaras.hpp),
// the same function for the body-fitted and the fixed-grid fluid.
//
// Axisymmetric: the sheet is the surface of revolution of the meridian, and
// for points and sheet at r >= 0 the nearest point of that surface lies in
// the point's own meridian plane (the mirrored meridian at -r is never
// nearer), so the planar distance to the polyline is the exact 3-D distance.
#pragma once

#include <cstddef>
#include <vector>

namespace cosim::physics {

class SheetDistance {
 public:
  SheetDistance() = default;
  // nodes (r[k], y[k]) [m], at least two, joined in order by straight segments.
  SheetDistance(const std::vector<double>& r, const std::vector<double>& y);

  // The distance from (r, y) to the nearest point of the polyline [m].
  double operator()(double r, double y) const;
  // The same for n points, into d.
  void distances(const double* r, const double* y, std::size_t n, double* d) const;
  std::size_t segments() const { return ar_.size(); }

 private:
  // Per segment: its start, its direction (end minus start) and 1 / |direction|^2
  // (0 for a segment of zero length: its start is its nearest point).
  std::vector<double> ar_, ay_, dr_, dy_, inv_length2_;
};

}  // namespace cosim::physics
