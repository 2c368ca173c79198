// Time discretisation of the ALE momentum equation: backward Euler (first
// order, the default) or the variable-step BDF2 (second order), with the
// geometric conservation law that belongs to each.
//
// BDF2 on steps dt = t^{n+1} - t^n and dt_prev = t^n - t^{n-1}, w = dt / dt_prev:
//   d(V u)/dt at t^{n+1} ~ (a0 V^{n+1} u^{n+1} + a1 V^n u^n + a2 V^{n-1} u^{n-1}) / dt,
//   a0 = (1 + 2w) / (1 + w),  a1 = -(1 + w),  a2 = w^2 / (1 + w)   (w = 1: 3/2, -2, 1/2).
// Backward Euler is a0 = 1, a1 = -1, a2 = 0; BDF2's first step (no level n-1),
// any step more than 1 + sqrt(2) times the last (the zero-stability bound
// of variable-step BDF2, Grigorieff 1983) and a step in which a cell shrinks
// too fast (time_weights) take it.
//
// GCL. A uniform field stays uniform when the grid fluxes of the step satisfy,
// cell by cell, sum_f G*_f = (a0 V^{n+1} + a1 V^n + a2 V^{n-1}) / dt. With the
// swept volumes dV_f of the two steps (grid_motion.hpp: they sum to
// V^{n+1} - V^n and to V^n - V^{n-1}) and a0 + a1 + a2 = 0:
//   G*_f = (a0 dV^{n+1}_f - a2 dV^n_f) / dt,
// exact to round-off on any grid motion. G* is the grid flux of the whole BDF2
// step (convection by F - G*, the wall fluxes, the stable step).
//
// Convecting flux and explicit remainder, extrapolated to t^{n+1} at second
// order, F_e = (1 + w) F^n - w F^{n-1} (divergence-free: both are), u_e the
// same for the velocity; the implicit predictor (implicit_momentum.hpp) then
// solves, in delta form about u_e with J its first-order operator,
//   (a0 V^{n+1} - dt J) du = -(a0 V^{n+1} u_e + a1 V^n u^n + a2 V^{n-1} u^{n-1})
//                            + dt [R(u_e) - V^{n+1} grad(p^n)/rho + V^{n+1} f(t^{n+1})],
//   u* = u_e + du,
// i.e. R(u^{n+1}) ~ J u^{n+1} + (R - J)(u_e): the deferred-correction remainder is
// taken at the extrapolated level, O(dt^2). Pressure increment (incremental
// projection, projection.hpp) with the BDF2 weight: u^{n+1} = u* - (dt / a0)
// grad(p^{n+1} - p^n) / rho, so the splitting error is O(dt^2) in the velocity.
#pragma once

#include <vector>

namespace cosim::flow {

enum class TimeScheme { Euler, Bdf2 };

// The time level n-1 that BDF2 reads: part of the solver's state (and of its
// checkpoint), so that a restart repeats a step bit for bit.
struct PreviousTimeLevel {
  bool valid = false;          // false before the first step: that step is Euler
  double dt = 0.0;             // t^n - t^{n-1} [s]
  std::vector<double> u, v;    // cell velocities at t^{n-1} [m/s]
  std::vector<double> volume;  // cell volumes at t^{n-1} [m^3/rad or m^2]
  std::vector<double> swept;   // swept face volumes from grid n-1 to grid n [m^3/rad or m^2]
  std::vector<double> flux;    // fluid face fluxes of level n-1 [m^3/s per radian or m^2/s]
};

// Its members for a state list (state_fields.hpp).
template <class Field>
void visit_state(PreviousTimeLevel& l, Field&& field) {
  field("valid", l.valid), field("dt_s", l.dt), field("u", l.u), field("v", l.v), field("volume", l.volume);
  field("swept", l.swept), field("flux", l.flux);
}

struct TimeWeights {
  double a0 = 1.0, a1 = -1.0, a2 = 0.0;  // d(V u)/dt ~ (a0 (V u)^{n+1} + a1 (V u)^n + a2 (V u)^{n-1}) / dt
  double ratio = 0.0;                    // w = dt / dt_prev, the extrapolation factor (0: Euler)
};

// The weights of a step dt after `previous`, volume = V^n: Euler without a
// valid level n-1, beyond the zero-stability bound of the step ratio, or when
// a cell shrinks too fast for the BDF2 mass terms (a2 V^{n-1} >= (1 + w) V^n / 2).
TimeWeights time_weights(TimeScheme scheme, const PreviousTimeLevel& previous, double dt,
                         const std::vector<double>& volume);

// G* = (a0 swept - a2 swept_previous) / dt; swept may be empty (the grid did not move this step).
void step_grid_flux(const TimeWeights& w, const std::vector<double>& swept, const std::vector<double>& swept_previous,
                    double dt, std::vector<double>& grid_flux);

// out = (1 + w) now - w previous (out = now for Euler weights).
void extrapolate(const TimeWeights& w, const std::vector<double>& now, const std::vector<double>& previous,
                 std::vector<double>& out);

}  // namespace cosim::flow
