// The `structure` participant's state list (cosim/common/state_fields.hpp):
// where a repeated step (implicit coupling's checkpoint) or a restart goes on
// from. The checkpoint is a copy of MsdResumePoint; the restart archive visits
// it and, apart, the integrator's tallies.
#pragma once

#include "cosim/structure/msd_model.hpp"
#include "cosim/structure/ode_integrator.hpp"

#include <vector>

namespace cosim::structure {

// The integrator's state y at t, the bulge angles' warm start the next step's
// first evaluation begins from, and the one the evaluation of the diagnostics
// began from: the model keeps no other memory (msd_model.hpp), so with these
// a step evaluates bit for bit as the first attempt or the uninterrupted run.
// The peak load is the run's so far, over accepted steps only.
struct MsdResumePoint {
  double t = 0.0;  // [s]
  long step = 0;
  std::vector<double> y;  // the first-order system's state (msd_model.hpp) [m, m/s]
  BulgeAngleWarmStart warm, diagnosed_from;
  std::vector<double> pressure;  // dp at the canopy nodes held by the model [Pa]
  double peak_force = 0.0;       // largest load-cell force so far [N]
  double peak_time = 0.0;        // its time [s]
};

template <class Field>
void visit_state(MsdResumePoint& s, Field&& field) {
  field("t_s", s.t), field("step", s.step), field("y", s.y), field("warm_start", s.warm);
  field("diagnosed_from", s.diagnosed_from), field("dp_pa", s.pressure), field("peak_force_n", s.peak_force);
  field("peak_time_s", s.peak_time);
}

template <class Field>
void visit_state(BulgeAngleWarmStart& s, Field&& field) {
  field("psi_rad", s.psi);
}

// Counts over every attempt, repeated steps included: archived, never restored by a repeat.
template <class Field>
void visit_state(IntegratorStats& s, Field&& field) {
  field("steps", s.steps), field("rhs_evals", s.rhs_evals), field("jac_evals", s.jac_evals);
  field("newton_iters", s.newton_iters), field("newton_fails", s.newton_fails);
  field("error_test_fails", s.error_test_fails), field("jac_rhs_evals", s.jac_rhs_evals);
  field("last_order", s.last_order), field("last_step_s", s.last_step);
}

}  // namespace cosim::structure
