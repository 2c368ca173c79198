// A sphere surface gives a valid, near-orthogonal grid; first-cell
// spacing within 5% of the requested value; wall angle within 5 degrees of 90.
#include "cosim/grid/c_grid.hpp"
#include "cosim/grid/quality.hpp"

#include <gtest/gtest.h>

#include <iostream>

using namespace cosim;
using namespace cosim::grid;

TEST(SphereGrid, ValidOrthogonalWithTheRequestedFirstCell) {
  GridSettings s;
  s.body = BodyKind::Solid;
  s.cells_around = 70;
  s.cells_out = 60;
  s.first_cell_m = 0.005;       // sphere of diameter 1 m
  s.far_field_radius_m = 15.0;  // 15 diameters
  CGrid grid(s);
  const SolveReport r = grid.generate(sphere_meridian(0.5, 91), 0.0);
  EXPECT_TRUE(r.converged);
  const QualityReport q = assess_quality(grid.grid(), grid.layout(), s.first_cell_m);
  std::cout << "[sphere] sweeps " << r.iterations << ", first-cell error " << q.worst_first_cell_error
            << ", worst wall angle " << q.worst_wall_angle_deg << " deg\n  " << format_quality(q) << "\n";
  EXPECT_EQ(q.folded_cells, 0);
  EXPECT_GT(q.min_jacobian, 0.0);
  EXPECT_LT(q.worst_first_cell_error, 0.05);
  EXPECT_LT(q.worst_wall_angle_deg, 5.0);
  // Far field: a semicircle of the requested radius about the sphere's centre.
  const auto& g = grid.grid();
  for (int i = 0; i <= g.ni; ++i) EXPECT_NEAR(std::hypot(g.X(i, g.nj), g.Y(i, g.nj)), 15.0, 1e-12);
  // The axis vertices stay on the axis.
  for (int j = 0; j <= g.nj; ++j) {
    EXPECT_EQ(g.X(0, j), 0.0);
    EXPECT_EQ(g.X(g.ni, j), 0.0);
  }
}

// The per-iteration fold check agrees with the full quality report: none on the
// generated grid, and the same cells once an interior vertex is pushed across
// its neighbours.
TEST(SphereGrid, FoldCheckFindsTheCellsOfAPushedVertex) {
  GridSettings s;
  s.body = BodyKind::Solid;
  s.cells_around = 40;
  s.cells_out = 30;
  s.first_cell_m = 0.01;
  s.far_field_radius_m = 10.0;
  CGrid grid(s);
  grid.generate(sphere_meridian(0.5, 61), 0.0);
  StructuredGrid g = grid.grid();
  EXPECT_EQ(find_folded_cells(g).folded_cells, 0);
  const int i = 20, j = 10;
  // Past the vertex (i+1, j+1) diagonally: the four cells around (i, j) turn over.
  g.X(i, j) = g.X(i + 1, j + 1) + (g.X(i + 1, j + 1) - g.X(i, j));
  g.Y(i, j) = g.Y(i + 1, j + 1) + (g.Y(i + 1, j + 1) - g.Y(i, j));
  const QualityReport full = assess_quality(g, grid.layout(), s.first_cell_m);
  const QualityReport fast = find_folded_cells(g);
  EXPECT_GT(full.folded_cells, 0);
  EXPECT_EQ(fast.folded_cells, full.folded_cells);
  EXPECT_EQ(fast.first_folded_cell.i, full.first_folded_cell.i);
  EXPECT_EQ(fast.first_folded_cell.j, full.first_folded_cell.j);
}
