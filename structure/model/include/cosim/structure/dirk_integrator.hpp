// A fixed-step diagonally implicit Runge-Kutta integrator (SUNDIALS ARKODE
// ARKStep, implicit only) for y' = f(t, y), band direct linear solver with the
// difference band Jacobian of band_jacobian.hpp. Each coupling step (a
// "window") is cut into a fixed number of equal substeps, so the response of a
// window is a smooth, deterministic function of its start state and loads at
// a fixed cost, whatever happened before: a one-step method has no history,
// and ARKODE is re-initialised at every window's start.
//
// The Jacobian is evaluated once at the start state of a window (with the
// window's loads) and reused while windows start from that same state: the
// coupling iterations of one step and their repetitions share it, so a
// repeated window is bit-identical to the first, and one Jacobian serves a
// whole coupling step. Within a window, a Newton convergence failure makes
// ARKODE ask for a fresh one at its current state.
//
// Tables (ARKODE's names; all L-stable and stiffly accurate, so the stiff
// segment modes of the chain are damped, never amplified, at any step):
//   trbdf2   ARKODE_TRBDF2_3_3_2, TR-BDF2 (Bank et al. 1985) as an ESDIRK:
//            an explicit first stage and 2 implicit stages, order 2
//   esdirk3  ARKODE_ARK324L2SA_DIRK_4_2_3 (Kennedy & Carpenter 2003), an
//            explicit first stage and 3 implicit stages, order 3
// Every SUNDIALS return code is checked; a failure throws IntegratorError with
// the flag's name, the coupling step and the time.
#pragma once

#include "cosim/structure/ode_integrator.hpp"

#include <memory>
#include <string>
#include <vector>

namespace cosim::structure {

struct DirkSettings {
  enum class Table { trbdf2, esdirk3 } table = Table::trbdf2;
  int substeps = 1;                        // equal substeps per advance_to call
  double relative_tolerance = 1e-6;        // weights of the Newton convergence test
  std::vector<double> absolute_tolerance;  // one per component
  int max_newton_iterations = 5;           // per stage (ARKODE: 3): a stage starts from y_n, not extrapolated
};

std::string table_name(DirkSettings::Table table);

class DirkIntegrator : public OdeIntegrator {
 public:
  DirkIntegrator(OdeSystem& system, double t0, const std::vector<double>& y0, const DirkSettings& settings);
  ~DirkIntegrator();
  DirkIntegrator(const DirkIntegrator&) = delete;
  DirkIntegrator& operator=(const DirkIntegrator&) = delete;

  void advance_to(double t_end, long step) override;
  void reinit(double t0, const std::vector<double>& y0) override;
  double time() const override { return t_; }
  const double* state() const override;
  IntegratorStats stats() const override;
  std::string name() const override;
  int size() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double t_ = 0.0;
};

}  // namespace cosim::structure
