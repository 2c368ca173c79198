// A fixed-step Runge-Kutta integrator with SUNDIALS ARKODE's tables for
// y' = f(t, y): explicit, stepped here from ARKODE's Butcher table (ARKStep's
// own per-step work, error weights and interpolation that a fixed explicit
// step does not use, cost more than the C-9's two right-hand sides of a Heun
// step: 370 against 210 us per coupling iteration), or diagonally implicit by
// ARKODE ARKStep with the band direct linear solver and the difference band
// Jacobian of band_jacobian.hpp. Each coupling
// step (a "window") is cut into equal substeps, so the response of a window is
// a deterministic function of its start state and loads at a fixed cost,
// whatever happened before: a one-step method has no history, and ARKODE is
// re-initialised at every window's start (implicit tables).
//
// Tables (ARKODE's names):
//   rk2      ARKODE_HEUN_EULER_2_1_2, Heun's method, 2 stages, order 2
//   rk3      ARKODE_KNOTH_WOLKE_3_3, 3 stages, order 3
//   trbdf2   ARKODE_TRBDF2_3_3_2, TR-BDF2 (Bank et al. 1985) as an ESDIRK:
//            an explicit first stage and 2 implicit stages, order 2, L-stable
//   esdirk3  ARKODE_ARK324L2SA_DIRK_4_2_3 (Kennedy & Carpenter 2003), an
//            explicit first stage and 3 implicit stages, order 3, L-stable
// The explicit tables are stable for |lambda h| below about 2 (rk2) and 2.5
// (rk3) on the negative real axis; the substep must respect the stiffest
// damped mode. The implicit ones are stable at any step, but their Newton
// iteration need not converge where the RHS has kinks (a segment going slack
// or taut, the damper's onset): with a fixed step that stops the run.
//
// Implicit tables: the Jacobian is evaluated once at the start state of a
// window (with the window's loads) and reused while windows start from that
// same state: the coupling iterations of one step and their repetitions share
// it, so a repeated window is bit-identical to the first. Within a window, a
// Newton convergence failure makes ARKODE ask for a fresh one at its state.
// The Newton iteration of each stage either runs to convergence on the
// tolerances or takes a fixed number of iterations (FixedStepSettings).
#pragma once

#include "cosim/structure/ode_integrator.hpp"

#include <memory>
#include <string>
#include <vector>

namespace cosim::structure {

struct FixedStepSettings {
  enum class Table { rk2, rk3, trbdf2, esdirk3 } table = Table::rk3;
  // Equal substeps per advance_to call: `substeps`, or, with max_substep > 0,
  // the fewest whose length is at most max_substep [s].
  int substeps = 1;
  double max_substep = 0.0;
  double relative_tolerance = 1e-6;        // weights of the Newton convergence test
  std::vector<double> absolute_tolerance;  // one per component
  // Newton iterations per stage: 0 iterates until ARKODE's convergence test
  // on the tolerances passes (at most max_newton_iterations; a failure stops
  // the run, since a fixed step cannot shrink); K > 0 takes exactly K, so the
  // window's result is a smooth function of its loads and its cost is fixed
  // (a simplified Newton with the window's Jacobian, converged or not: at a
  // segment's slack/taut kink Newton need not converge).
  int newton_iterations = 0;
  int max_newton_iterations = 5;  // with newton_iterations = 0 (ARKODE: 3; a stage starts from y_n)
};

std::string table_name(FixedStepSettings::Table table);
bool is_implicit(FixedStepSettings::Table table);

class FixedStepIntegrator : public OdeIntegrator {
 public:
  FixedStepIntegrator(OdeSystem& system, double t0, const std::vector<double>& y0, const FixedStepSettings& settings);
  ~FixedStepIntegrator() override;
  FixedStepIntegrator(const FixedStepIntegrator&) = delete;
  FixedStepIntegrator& operator=(const FixedStepIntegrator&) = delete;

  void advance_to(double t_end, long step) override;
  void reinit(double t0, const std::vector<double>& y0) override;
  double time() const override { return t_; }
  const double* state() const override;
  IntegratorStats stats() const override;
  void continue_counts(const IntegratorStats& before) override;
  std::string name() const override;
  int size() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double t_ = 0.0;
};

}  // namespace cosim::structure
