// The momentum's viscous terms with an effective viscosity by face and cell
// (viscosity.hpp): the same numbers as the molecular scalar when the fields
// hold it, and, for a linear shear on a Cartesian grid, the exact flux
// difference nu_top - nu_bottom of each cell.
#include "cosim/flow/implicit_momentum.hpp"
#include "cosim/flow/momentum.hpp"
#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cosim::flow {
namespace {

TEST(EffectiveViscosity, UniformFieldsGiveTheMolecularResultBitForBit) {
  const FvMesh m = testing::stretched_wall_mesh(24, 16);
  Boundaries bc;
  bc.resize(m);
  bc[Side::West].kind = BoundaryKind::Axis;
  for (Side s : {Side::East, Side::South, Side::North}) bc[s].kind = BoundaryKind::FarField;
  const int nc = m.cells(), nf = m.faces();
  std::vector<double> u(nc), v(nc), flux(nf);
  for (int c = 0; c < nc; ++c) u[c] = std::sin(0.7 * c), v[c] = std::cos(0.3 * c);
  for (int f = 0; f < nf; ++f) flux[f] = 1e-3 * std::sin(1.3 * f);
  const double nu = 1.5e-3;
  const std::vector<double> at_faces(nf, nu), at_cells(nc, nu);
  MomentumWorkspace w;
  std::vector<double> ru1, rv1, ru2, rv2;
  momentum_rate(m, bc, nu, flux, u, v, w, ru1, rv1);
  momentum_rate(m, bc, Viscosity(nu, at_faces, at_cells), flux, u, v, w, ru2, rv2);
  EXPECT_EQ(ru1, ru2);
  EXPECT_EQ(rv1, rv2);

  ImplicitMomentum a, b;
  a.assemble(m, nu, 0.01, flux);
  b.assemble(m, Viscosity(nu, at_faces, at_cells), 0.01, flux);
  std::vector<double> du1, dv1, du2, dv2;
  a.solve(ru1, rv1, du1, dv1, 1e-12, 200);
  b.solve(ru1, rv1, du2, dv2, 1e-12, 200);
  EXPECT_EQ(du1, du2);
  EXPECT_EQ(dv1, dv2);
}

// u = a y on a uniform planar grid at rest: every horizontal face carries
// nu_f a dx, so an interior cell's rate is a dx (nu_top - nu_bottom).
TEST(EffectiveViscosity, LinearShearCarriesTheFaceViscosity) {
  const int ni = 8, nj = 6;
  const FvMesh m = build_mesh(testing::rectangle(ni, nj, 0.0, 2.0, 0.0, 1.5), Geometry::Planar);
  const double dx = 2.0 / ni, shear = 3.0, nu = 1e-2;
  Boundaries bc;
  bc.resize(m);
  for (BoundarySide& s : bc.sides) s.kind = BoundaryKind::FarField;
  std::vector<double> u(m.cells()), v(m.cells(), 0.0), flux(m.faces(), 0.0);
  for (int c = 0; c < m.cells(); ++c) u[c] = shear * m.yc[c];
  std::vector<double> at_faces(m.faces()), at_cells(m.cells(), nu);
  for (int f = 0; f < m.faces(); ++f) at_faces[f] = nu * (1.0 + 0.1 * f);
  MomentumWorkspace w;
  std::vector<double> ru, rv;
  momentum_rate(m, bc, Viscosity(nu, at_faces, at_cells), flux, u, v, w, ru, rv);
  for (int i = 1; i < ni - 1; ++i)
    for (int j = 1; j < nj - 1; ++j) {
      const double expected = shear * dx * (at_faces[m.eta_face(i, j + 1)] - at_faces[m.eta_face(i, j)]);
      EXPECT_NEAR(ru[m.cell(i, j)], expected, 1e-13) << "cell " << i << ", " << j;
      EXPECT_NEAR(rv[m.cell(i, j)], 0.0, 1e-13);
    }
}

}  // namespace
}  // namespace cosim::flow
