// Algebraic grids for the flow solver's unit tests: rectangles, perturbed
// and moving versions of them.
#pragma once

#include "cosim/flow/fv_mesh.hpp"

#include <cmath>
#include <functional>

namespace cosim::flow::testing {

// (ni x nj) cells on [x0, x1] x [y0, y1], mapped by `warp` (unit square -> plane) if given.
inline StructuredGrid rectangle(int ni, int nj, double x0, double x1, double y0, double y1,
                                const std::function<void(double, double, double&, double&)>& warp = {}) {
  StructuredGrid g(ni, nj);
  for (int i = 0; i <= ni; ++i)
    for (int j = 0; j <= nj; ++j) {
      double s = double(i) / ni, t = double(j) / nj, x = x0 + (x1 - x0) * s, y = y0 + (y1 - y0) * t;
      if (warp) warp(s, t, x, y);
      g.X(i, j) = x, g.Y(i, j) = y;
    }
  return g;
}

// Advances a solver over `duration` in `steps` equal steps, each after set_boundary(t) has
// set the boundary values for its end t (exact solutions with time-dependent boundaries).
template <class Solver, class SetBoundary>
void advance_equal_steps(Solver& s, double duration, int steps, SetBoundary set_boundary) {
  const double dt = duration / steps, t0 = s.time();
  for (int n = 1; n <= steps; ++n) {
    set_boundary(t0 + n * dt);
    s.advance(dt);
  }
}

}  // namespace cosim::flow::testing
