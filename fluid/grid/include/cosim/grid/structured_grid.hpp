// The single-block structured grid: vertices (i, j), i = 0..ni along the body
// surface (xi), j = 0..nj outward (eta). Row j = 0 is the body surface, row
// j = nj the far field, columns i = 0 and i = ni lie on the symmetry axis above
// and below the body. Storage is j-fastest, x[i * (nj + 1) + j], the layout of
// /grid/x in grid.h5. x is the radial coordinate r (axisymmetric) [m], y axial [m].
#pragma once

#include "cosim/common/state_archive.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace cosim::grid {

enum class Geometry { Axisymmetric, Planar };

struct StructuredGrid {
  int ni = 0, nj = 0;
  std::vector<double> x, y;

  StructuredGrid() = default;
  StructuredGrid(int cells_i, int cells_j) : ni(cells_i), nj(cells_j), x(vertices(), 0.0), y(vertices(), 0.0) {}

  std::size_t vertices() const { return static_cast<std::size_t>(ni + 1) * static_cast<std::size_t>(nj + 1); }
  std::size_t at(int i, int j) const { return static_cast<std::size_t>(i) * static_cast<std::size_t>(nj + 1) + j; }
  double& X(int i, int j) { return x[at(i, j)]; }
  double& Y(int i, int j) { return y[at(i, j)]; }
  double X(int i, int j) const { return x[at(i, j)]; }
  double Y(int i, int j) const { return y[at(i, j)]; }
};

// Its members for a state list (state_fields.hpp): the names of archive_grid.
template <class Field>
void visit_state(StructuredGrid& g, Field&& field) {
  field("ni", g.ni), field("nj", g.nj), field("x", g.x), field("y", g.y);
}

// Restart: a grid as entries NAME/ni, NAME/nj, NAME/x, NAME/y (saved or loaded).
inline void archive_grid(StateArchive& a, const std::string& name, StructuredGrid& g) {
  auto s = a.scope(name);
  a.field("ni", g.ni), a.field("nj", g.nj), a.field("x", g.x), a.field("y", g.y);
}

}  // namespace cosim::grid
