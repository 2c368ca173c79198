// One RAII owner of every SUNDIALS object needed to integrate an ODE system
// y' = f(t, y) with CVODE (BDF, Newton, dense or band direct linear solver):
// the SUNContext, the state N_Vector, the tolerance vector, the matrix, the
// linear solver and the CVODE memory. Each coupling step is advanced exactly
// to its end with CVodeSetStopTime. Every SUNDIALS return code is checked; a
// failure throws CvodeError with the flag's name, the coupling step and the time.
#pragma once

#include "cosim/structure/ode_integrator.hpp"

#include <memory>
#include <string>
#include <vector>

namespace cosim::structure {

struct CvodeSettings {
  enum class LinearSolver { band, dense } linear_solver = LinearSolver::band;
  double relative_tolerance = 1e-6;
  std::vector<double> absolute_tolerance;  // one per component
  long max_steps = 20000;                  // per advance_to call
  int max_order = 5;
  double max_step = 0.0;  // 0: unlimited
};

using CvodeError = IntegratorError;
using CvodeStats = IntegratorStats;

class CvodeIntegrator : public OdeIntegrator {
 public:
  CvodeIntegrator(OdeSystem& system, double t0, const std::vector<double>& y0, const CvodeSettings& settings);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  void advance_to(double t_end, long step) override;
  void reinit(double t0, const std::vector<double>& y0) override;
  void continue_counts(const IntegratorStats& before) override;
  double time() const override { return t_; }
  const double* state() const override;
  // Counts since construction, over every reinit (CVodeReInit zeroes CVODE's own).
  CvodeStats stats() const override;
  std::string name() const override { return "CVODE"; }
  int size() const override;

 private:
  CvodeStats counters_since_reinit() const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double t_ = 0.0;
  CvodeStats before_reinit_;  // totals of the integrations before the last reinit
};

}  // namespace cosim::structure
