// Algebraic grids for the flow solver's unit tests: rectangles, perturbed
// and moving versions of them.
#pragma once

#include "cosim/flow/fv_mesh.hpp"
#include "cosim/flow/pressure_solver.hpp"

#include <cmath>
#include <functional>
#include <vector>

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

// An axisymmetric (ni x nj) mesh off the axis, wavy in x and stretched towards
// y = 0 (thin cells, like a wall's): the pressure solvers' test grid.
inline FvMesh stretched_wall_mesh(int ni, int nj) {
  StructuredGrid g = rectangle(ni, nj, 0.0, 1.0, 0.0, 1.0, [](double s, double t, double& x, double& y) {
    x = 0.02 + s + 0.05 * std::sin(M_PI * s) * std::sin(2 * M_PI * t);
    y = (std::exp(3 * t) - 1) / (std::exp(3.0) - 1);
  });
  return build_mesh(g, Geometry::Axisymmetric);
}

// Pressure links as a baffle along the wall row makes them: cell (k, 0) to
// cell (ni - 1 - k, 0), coefficients 0.3, 0.6, 0.9 in turn.
inline std::vector<PressureLink> wall_row_links(const FvMesh& m) {
  std::vector<PressureLink> links;
  for (int k = 0; k < m.ni / 2; ++k) links.push_back({m.cell(k, 0), m.cell(m.ni - 1 - k, 0), 0.3 * (1 + k % 3)});
  return links;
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
