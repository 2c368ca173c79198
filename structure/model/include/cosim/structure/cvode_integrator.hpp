// One RAII owner of every SUNDIALS object needed to integrate an ODE system
// y' = f(t, y) with CVODE (BDF, Newton, dense or band direct linear solver):
// the SUNContext, the state N_Vector, the tolerance vector, the matrix, the
// linear solver and the CVODE memory. Each coupling step is advanced exactly
// to its end with CVodeSetStopTime. Every SUNDIALS return code is checked; a
// failure throws CvodeError with the flag's name, the coupling step and the time.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace cosim::structure {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int size() const = 0;
  virtual void rhs(double t, const double* y, double* ydot) = 0;
  // Band solver: half-bandwidths of the Jacobian, and the (few) columns whose
  // influence reaches outside the band; the band Jacobian is built by
  // differences with those columns perturbed on their own so they do not
  // pollute the band (their out-of-band entries are left out of the matrix).
  virtual int upper_bandwidth() const { return size() - 1; }
  virtual int lower_bandwidth() const { return size() - 1; }
  virtual std::vector<int> out_of_band_columns() const { return {}; }
};

struct CvodeSettings {
  enum class LinearSolver { band, dense } linear_solver = LinearSolver::band;
  double relative_tolerance = 1e-6;
  std::vector<double> absolute_tolerance;  // one per component
  long max_steps = 20000;                  // per advance_to call
  int max_order = 5;
  double max_step = 0.0;                   // 0: unlimited
};

class CvodeError : public std::runtime_error {
 public:
  CvodeError(const std::string& what, std::string flag) : std::runtime_error(what), flag_(std::move(flag)) {}
  const std::string& flag() const { return flag_; }

 private:
  std::string flag_;
};

struct CvodeStats {
  long steps = 0, rhs_evals = 0, jac_evals = 0, newton_iters = 0, newton_fails = 0, error_test_fails = 0;
  long jac_rhs_evals = 0;  // RHS calls spent on the difference Jacobian
  int last_order = 0;
  double last_step = 0.0;
};

class CvodeIntegrator {
 public:
  CvodeIntegrator(OdeSystem& system, double t0, const std::vector<double>& y0, const CvodeSettings& settings);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Integrates from time() to exactly t_end (> time()). `step` only labels errors.
  void advance_to(double t_end, long step);
  // Restarts from (t0, y0), e.g. after an external change of the state.
  void reinit(double t0, const std::vector<double>& y0);
  // Restart: right after reinit(), the counts go on from `before` (the stats()
  // of the run this one continues).
  void continue_counts(const CvodeStats& before);

  double time() const { return t_; }
  const double* state() const;
  std::vector<double> state_vector() const;
  // Counts since construction, over every reinit (CVodeReInit zeroes CVODE's own).
  CvodeStats stats() const;

 private:
  CvodeStats counters_since_reinit() const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double t_ = 0.0;
  CvodeStats before_reinit_;  // totals of the integrations before the last reinit
};

}  // namespace cosim::structure
