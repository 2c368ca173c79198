// Pressure at the canopy surface and dp at the structure nodes; the wall
// velocities mapped the other way.
//
// Surface node pressure: the wall pressure of the faces beside a CFD surface
// node, each extrapolated linearly from its cell to the face midpoint with the
// cell gradient, averaged over the node's two faces; a node on the axis takes
// its one face (the paper averages the two cell-centre values, and the axis node
// takes the corner cell; the wall extrapolation removes the half-cell offset).
// Thin shell: upper surface node k is wall vertex k, lower is ni - k (layout);
// dp = p_lower - p_upper. Solid body: dp = -p_surface (relative to the inside
// reference 0), proto/PROTOCOL.md §3.1. Two mappings to the structure nodes
// (docs/fluid.md, "Loads mapping"):
//   interpolation  Lagrange interpolation along normalised arc length (the
//                  paper's; coupler's LagrangeMap, CFD surface -> structure);
//   conservative   the transpose of the kinematic map N (structure -> CFD
//                  surface, the one that places the wall and gives its
//                  velocity), area weighted: dp_i = sum_k N_ki A_k dp_k /
//                  sum_k N_ki A_k. The pressure work on the structure then
//                  equals the work of the CFD wall pressure on the wall motion
//                  the structure imposed, so the added mass the structure feels
//                  is N^T M N, never negative; a uniform dp maps exactly.
#pragma once

#include "cosim/common/geometry.hpp"
#include "cosim/grid/surface_curve.hpp"

#include <vector>

namespace cosim::flow {

struct SurfacePressure {
  std::vector<double> upper, lower;  // at the CFD surface nodes (layout.sigma) [Pa]; solid: lower = 0
};

// wall_face_p: the ni wall-face pressures (row j = 0).
SurfacePressure surface_pressure(const std::vector<double>& wall_face_p, const grid::SurfaceLayout& layout);

// dp, p_upper, p_lower at the structure nodes of `structure` (apex -> skirt or pole -> pole).
struct NodeLoads {
  std::vector<double> dp, upper, lower;
};

// Their members for a state list (state_fields.hpp) [Pa].
template <class Field>
void visit_state(SurfacePressure& s, Field&& field) {
  field("upper_pa", s.upper), field("lower_pa", s.lower);
}
template <class Field>
void visit_state(NodeLoads& s, Field&& field) {
  field("dp_pa", s.dp), field("upper_pa", s.upper), field("lower_pa", s.lower);
}
NodeLoads node_loads(const SurfacePressure& sp, const grid::SurfaceLayout& layout, const Meridian& structure,
                     int degree);
// kinematic_degree: the degree of the structure -> CFD surface map (the grid's
// interpolation_degree); axisymmetric: ring areas 2 pi r ds, else ds per unit depth.
NodeLoads conservative_node_loads(const SurfacePressure& sp, const grid::SurfaceLayout& layout,
                                  const Meridian& structure, int kinematic_degree, bool axisymmetric);

// Velocities of the ni wall faces from the structure node velocities (u, v).
void wall_face_velocity(const Meridian& structure, const std::vector<double>& u, const std::vector<double>& v,
                        const grid::SurfaceLayout& layout, int degree, std::vector<double>& face_u,
                        std::vector<double>& face_v);

}  // namespace cosim::flow
