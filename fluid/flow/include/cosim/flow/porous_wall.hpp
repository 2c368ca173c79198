// A porous fabric as a baffle: pairs of Wall faces across the fabric (the
// upper and lower surface of the thin shell, or any two boundary faces) that
// exchange one volume flux Q per pair [m^3/s per radian, or per metre],
// out of the cell of the `from` face and into the cell of the `to` face.
//
// Law: the through-flow velocity relative to the fabric, w = Q / S (S the
// mean area of the two faces), is set by the pressure difference across it,
//   dp = p_from - p_to = a w + b w |w|          (Darcy a, Ergun-type b),
// with p the wall-face pressures: the cell pressure extrapolated to the face
// with the cell gradient, as the surface loads take them, so that the dp that
// drives the flow is the dp the structure receives.
//
// In the projection Q is implicit in the new pressure. The law is linearised
// about the last through-flow, R = a + b |w_prev| (Picard: exact once w stops
// changing), and the face pressure is p^{n+1}_c + grad(p^n)_c . (x_f - x_c)
// (the gradient part lagged), with p^{n+1} = p^n + rho q / dt:
//   Q = (S / R) dp_lagged + k (q_from - q_to),   k = S rho / (dt R).
// The first part goes into the predictor fluxes, the second is a link of the
// pressure equation between the two cells (pressure_solver.hpp): the 5-point
// operator plus one symmetric positive coefficient per pair. Each face then
// carries F = G + Q out of its cell (`from`) or into it (`to`): its grid flux G
// stays the fabric's motion, so the GCL is untouched, and Q leaves one cell
// and enters the other, so mass is conserved cell by cell to the solver's
// tolerance.
//
// Momentum: the boundary velocity of a porous face is the fabric's plus the
// relative normal velocity Q / |S_f| (BoundarySide::through), and the relative
// flux F - G = +-Q convects momentum through the face like the far field:
// inflow takes the boundary value, outflow the upwind cell's.
#pragma once

#include "cosim/flow/boundary_conditions.hpp"
#include "cosim/flow/fv_mesh.hpp"
#include "cosim/flow/pressure_solver.hpp"

#include <vector>

namespace cosim::flow {

// dp = linear w + quadratic w |w|  [Pa], w [m/s].
struct PorousLaw {
  double linear = 0.0;     // a [Pa s/m]
  double quadratic = 0.0;  // b [Pa s^2/m^2]
  bool porous() const { return linear > 0.0 || quadratic > 0.0; }
  double pressure_difference(double w) const;
  // The secant resistance about w: dp = R(w) w.
  double resistance(double w) const;
  // The velocity at pressure difference dp (the law inverted).
  double velocity(double dp) const;
};

// From a cloth's rated permeability: rated_flow [m/s] at rated_dp [Pa], with the
// share f in [0, 1) of rated_dp that the quadratic term carries at the rated flow:
// a = (1 - f) dp_r / w_r, b = f dp_r / w_r^2. rated_flow = 0 is a solid wall.
PorousLaw porous_law_from_rating(double rated_flow_m_per_s, double rated_dp_pa, double quadratic_fraction);

struct PorousFacePair {
  int from = -1, to = -1;  // boundary faces; positive through-flow leaves from's cell, enters to's
};

class PorousBaffle {
 public:
  PorousBaffle() = default;
  PorousBaffle(const PorousLaw& law, std::vector<PorousFacePair> pairs);

  bool active() const { return law_.porous() && !pairs_.empty(); }
  const PorousLaw& law() const { return law_; }
  const std::vector<PorousFacePair>& pairs() const { return pairs_; }

  // Throws unless every face is a boundary face of a Wall side, used once.
  void check(const FvMesh& mesh, const Boundaries& bc) const;
  // The through-flow between steps: w of the last step [m/s] and Q [m^3/s
  // per radian] per pair; part of the flow's state (FlowState), passed in.
  struct State {
    std::vector<double> velocity, flow;
  };
  // Solid again (w = 0, no through velocity): the initial projection.
  void reset(const FvMesh& mesh, Boundaries& bc, State& state) const;
  // Step part 1, after the predictor fluxes: the links of the pressure
  // equation and the lagged part of Q added to the pair faces' fluxes,
  // linearised about `state`'s w. p, gpx, gpy: p^n and its cell gradient on
  // this step's grid.
  std::vector<PressureLink> prepare(const FvMesh& mesh, const std::vector<double>& p, const std::vector<double>& gpx,
                                    const std::vector<double>& gpy, double dt_over_rho, const State& state,
                                    std::vector<double>& flux);
  // Step part 2, after the pressure solve: Q with the increment q, the pair
  // faces' fluxes, w and Q into `state`, and the boundary through velocities.
  void correct(const FvMesh& mesh, const std::vector<double>& q, std::vector<double>& flux, Boundaries& bc,
               State& state);
  static double total_flow(const State& state);  // sum of Q over the pairs [m^3/s per radian]
  // Outward orientation of a boundary face's S relative to its inner cell (+1 or -1).
  static double outward(const FvMesh& mesh, int face) { return mesh.minus[face] >= 0 ? 1.0 : -1.0; }
  static double pair_area(const FvMesh& mesh, const PorousFacePair& p) {
    return 0.5 * (mesh.area[p.from] + mesh.area[p.to]);
  }

 private:
  PorousLaw law_;
  std::vector<PorousFacePair> pairs_;
  std::vector<double> lagged_, link_;  // this step's (S / R) dp_lagged and k per pair
};

// Its members for a state list (state_fields.hpp).
template <class Field>
void visit_state(PorousBaffle::State& s, Field&& field) {
  field("velocity", s.velocity), field("flow", s.flow);
}

// The thin shell's pairs on the South (j = 0) wall of a C-grid: lower surface
// face ni - 1 - k (from, the inside) with upper face k (to), k < surface_cells;
// the skirt closure stays solid. Positive w is flow from the lower (inner) to
// the upper (outer) surface, driven by dp = p_lower - p_upper.
std::vector<PorousFacePair> thin_shell_pairs(const FvMesh& mesh, int surface_cells);

}  // namespace cosim::flow
