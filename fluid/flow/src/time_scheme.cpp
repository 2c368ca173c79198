// Backward Euler and variable-step BDF2 weights, the BDF2 grid fluxes and the
// BDF2 momentum predictor, see time_scheme.hpp.
#include "cosim/flow/time_scheme.hpp"

#include "cosim/flow/ale_solver.hpp"

#include <algorithm>
#include <cmath>

namespace cosim::flow {

TimeWeights time_weights(TimeScheme scheme, const PreviousTimeLevel& previous, double dt,
                         const std::vector<double>& volume) {
  TimeWeights w;
  if (scheme != TimeScheme::Bdf2 || !previous.valid || !(previous.dt > 0)) return w;
  const double ratio = dt / previous.dt;
  // Variable-step BDF2 is zero-stable for step ratios below 1 + sqrt(2).
  if (!(ratio < 1.0 + std::sqrt(2.0))) return w;
  const double a2 = ratio * ratio / (1.0 + ratio);
  // The mass terms on a shrinking cell: a cell that only sends its relative
  // flux out has e^{n+1} ((1 + w) V^n - a2 V^{n-1}) = (1 + w) V^n e^n - a2 V^{n-1} e^{n-1}
  // (the GCL in the diagonal), roots 1 and a2 V^{n-1} / ((1 + w) V^n - a2 V^{n-1}):
  // stable only while a2 V^{n-1} < (1 + w) V^n / 2 (w = 1: the cell less than
  // halves in a step). A grid that moves faster than that takes an Euler step.
  for (std::size_t c = 0; c < volume.size(); ++c)
    if (!(a2 * previous.volume[c] < 0.5 * (1.0 + ratio) * volume[c])) return w;
  w.ratio = ratio;
  w.a0 = (1.0 + 2.0 * ratio) / (1.0 + ratio);
  w.a1 = -(1.0 + ratio);
  w.a2 = a2;
  return w;
}

void step_grid_flux(const TimeWeights& w, const std::vector<double>& swept, const std::vector<double>& swept_previous,
                    double dt, std::vector<double>& G) {
  const bool now = !swept.empty(), before = w.a2 != 0.0 && !swept_previous.empty();
  for (std::size_t f = 0; f < G.size(); ++f)
    G[f] = ((now ? w.a0 * swept[f] : 0.0) - (before ? w.a2 * swept_previous[f] : 0.0)) / dt;
}

void extrapolate(const TimeWeights& w, const std::vector<double>& now, const std::vector<double>& previous,
                 std::vector<double>& out) {
  out.resize(now.size());
  if (w.ratio == 0.0) {
    out = now;
    return;
  }
  for (std::size_t k = 0; k < now.size(); ++k) out[k] = (1.0 + w.ratio) * now[k] - w.ratio * previous[k];
}

// (a0 V^{n+1} - dt J) du = rhs is solved as (V^{n+1} - (dt/a0) J) du = rhs / a0,
// the implicit operator of implicit_momentum.hpp with the step dt / a0. The
// deferred correction is iterated within the step (u^(0) = u_e, u^(k+1) =
// u^(k) + du with R and the BDF2 terms at u^(k)): one pass is the linearly
// implicit scheme with the remainder R - J at u_e, which on its own is less
// stable than BDF2 (an explicit part extrapolated over two levels: a
// sign-alternating mode grew by ~1.6 per step at CFL 5 on the GCL test);
// converged, it is BDF2 with R fully implicit for the step's fluxes.
void AleFlowSolver::bdf2_predictor(double dt, const TimeWeights& w, const std::vector<double>& rel,
                                   const std::vector<double>& fu, const std::vector<double>& fv, StepReport& report) {
  const FvMesh& m = state_.mesh;
  const int nc = m.cells();
  const Viscosity nu = viscosity();
  extrapolate(w, state_.u, state_.previous.u, ue_);
  extrapolate(w, state_.v, state_.previous.v, ve_);
  implicit_.assemble(m, nu, dt / w.a0, rel);
  const bool two_levels = w.a2 != 0.0;
  report.momentum_sweeps = 0;
  for (int pass = 0; pass < props_.implicit_max_corrections; ++pass) {
    momentum_rate(m, state_.bc, nu, rel, ue_, ve_, work_, ru1_, rv1_);
    for (int c = 0; c < nc; ++c) {
      double su = w.a0 * m.volume[c] * ue_[c] + w.a1 * v_old_[c] * state_.u[c];
      double sv = w.a0 * m.volume[c] * ve_[c] + w.a1 * v_old_[c] * state_.v[c];
      if (two_levels) {
        su += w.a2 * state_.previous.volume[c] * state_.previous.u[c];
        sv += w.a2 * state_.previous.volume[c] * state_.previous.v[c];
      }
      ru1_[c] = (dt * (ru1_[c] + fu[c]) - su) / w.a0;
      rv1_[c] = (dt * (rv1_[c] + fv[c]) - sv) / w.a0;
    }
    ImplicitSolveReport r =
        implicit_.solve(ru1_, rv1_, u1_, v1_, props_.implicit_tolerance, props_.implicit_max_sweeps);
    report.momentum_sweeps += r.sweeps;
    double change = 0, step_change = 0, size = 0;
    for (int c = 0; c < nc; ++c) {
      ue_[c] += u1_[c], ve_[c] += v1_[c];
      change = std::max(change, std::max(std::abs(u1_[c]), std::abs(v1_[c])));
      step_change = std::max(step_change, std::max(std::abs(ue_[c] - state_.u[c]), std::abs(ve_[c] - state_.v[c])));
      size = std::max(size, std::max(std::abs(ue_[c]), std::abs(ve_[c])));
    }
    // Converged: the last correction is below the tolerance of the step's change (or at round-off of u).
    if (change <= props_.implicit_tolerance * step_change || change <= 1e-14 * size) break;
  }
  state_.u.swap(ue_), state_.v.swap(ve_);
}

}  // namespace cosim::flow
