// Boundary conditions on the four sides of the structured grid.
//
//  Wall      no-slip, non-porous: velocity = the wall's (given per face); the
//            fluid volume flux through the face equals the face's grid flux,
//            so the relative flux F - G is zero (nothing crosses a moving wall).
//            A porous wall face (porous_wall.hpp) adds the through-flow along
//            its normal, and F - G is the baffle's flux.
//  FarField  prescribed velocity (lab frame; u = v = 0 for the parachute). The
//            convected value is the prescribed one where the relative flux
//            enters the domain and the upwind interior one where it leaves.
//            These faces also absorb any round-off imbalance of the boundary
//            fluxes so that the pressure equation stays compatible.
//  Axis      r = 0 (axisymmetric): every face there has zero area, so it carries
//            nothing; radial velocity 0. In planar geometry it is a symmetry plane.
//  Symmetry  slip plane: zero normal velocity and zero shear.
// Pressure is Neumann on every side (velocity is given everywhere it is needed);
// its face values for gradients are extrapolated from the cell with the lagged gradient.
#pragma once

#include "cosim/flow/fv_mesh.hpp"

#include <array>
#include <vector>

namespace cosim::flow {

enum class BoundaryKind { Wall, FarField, Axis, Symmetry };

struct BoundarySide {
  BoundaryKind kind = BoundaryKind::Wall;
  std::vector<double> u, v;  // face velocities [m/s] (Wall, FarField), one per face along the side
  // Wall faces of a porous baffle (porous_wall.hpp): the relative velocity
  // through the face along its normal out of the fluid domain [m/s], added to
  // (u, v); empty for a solid wall.
  std::vector<double> through;
};

struct Boundaries {
  std::array<BoundarySide, 4> sides;  // indexed by Side (W, E, S, N)
  BoundarySide& operator[](Side s) { return sides[static_cast<int>(s)]; }
  const BoundarySide& operator[](Side s) const { return sides[static_cast<int>(s)]; }
  // Sizes every side's velocity arrays for `mesh` (zero velocity).
  void resize(const FvMesh& mesh);
};

// Their members for a state list (state_fields.hpp).
template <class Field>
void visit_state(BoundarySide& b, Field&& field) {
  field("kind", b.kind), field("u", b.u), field("v", b.v), field("through", b.through);
}
template <class Field>
void visit_state(Boundaries& b, Field&& field) {
  field("sides", b.sides);
}

// Velocity at a boundary face for gradients and viscous fluxes, given the
// inner cell's velocity (up, vp).
void boundary_velocity(const FvMesh& mesh, const Boundaries& bc, int face, double up, double vp, double& ub,
                       double& vb);

}  // namespace cosim::flow
