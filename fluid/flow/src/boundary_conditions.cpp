// Boundary face values, see boundary_conditions.hpp.
#include "cosim/flow/boundary_conditions.hpp"

#include <cmath>

namespace cosim::flow {

void Boundaries::resize(const FvMesh& mesh) {
  for (int s = 0; s < 4; ++s) {
    int n = mesh.side_faces(static_cast<Side>(s));
    sides[s].u.assign(n, 0.0);
    sides[s].v.assign(n, 0.0);
  }
}

void boundary_velocity(const FvMesh& mesh, const Boundaries& bc, int f, double up, double vp, double& ub, double& vb) {
  int k = 0;
  Side s = mesh.side(f, &k);
  const BoundarySide& b = bc[s];
  switch (b.kind) {
    case BoundaryKind::Wall:
      ub = b.u[k], vb = b.v[k];
      if (!b.through.empty()) {  // porous: the fabric's velocity plus w along the outward normal
        const double w = (mesh.minus[f] >= 0 ? 1.0 : -1.0) * b.through[k] / mesh.area[f];
        ub += w * mesh.sx[f], vb += w * mesh.sy[f];
      }
      return;
    case BoundaryKind::FarField:
      ub = b.u[k], vb = b.v[k];
      return;
    case BoundaryKind::Axis:
      if (mesh.geometry == Geometry::Axisymmetric) {
        ub = 0.0, vb = vp;  // u_r = 0, zero normal gradient of the axial velocity
        return;
      }
      [[fallthrough]];
    case BoundaryKind::Symmetry: {
      // Mirror: remove the normal component, keep the tangential one.
      double s2 = mesh.sx[f] * mesh.sx[f] + mesh.sy[f] * mesh.sy[f];
      if (s2 == 0) {
        ub = up, vb = vp;
        return;
      }
      double un = (up * mesh.sx[f] + vp * mesh.sy[f]) / s2;
      ub = up - un * mesh.sx[f], vb = vp - un * mesh.sy[f];
      return;
    }
  }
}

}  // namespace cosim::flow
