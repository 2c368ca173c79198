// What the structure's time integrators share: the ODE system y' = f(t, y)
// they advance, their statistics and errors, and the interface the adapter
// drives (advance one coupling step exactly to its end, restart from a state).
// Two implementations: CvodeIntegrator (adaptive BDF, cvode_integrator.hpp)
// and FixedStepIntegrator (a fixed-step L-stable DIRK, fixed_step_integrator.hpp).
#pragma once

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
  // An RHS wrapper that carries a warm start from call to call (MsdOdeSystem:
  // the bulge angles' Newton start, msd_model.hpp) hands it out and takes it
  // back, so that the perturbed evaluations of a difference Jacobian can leave
  // it as they found it.
  virtual std::vector<double> warm_start() const { return {}; }
  virtual void restore_warm_start(const std::vector<double>&) {}
};

// A failure of the integrator, with the name of the SUNDIALS flag.
class IntegratorError : public std::runtime_error {
 public:
  IntegratorError(const std::string& what, std::string flag) : std::runtime_error(what), flag_(std::move(flag)) {}
  const std::string& flag() const { return flag_; }

 private:
  std::string flag_;
};

struct IntegratorStats {
  long steps = 0, rhs_evals = 0, jac_evals = 0, newton_iters = 0, newton_fails = 0, error_test_fails = 0;
  long jac_rhs_evals = 0;  // RHS calls spent on the difference Jacobian
  int last_order = 0;
  double last_step = 0.0;
};

class OdeIntegrator {
 public:
  virtual ~OdeIntegrator() = default;
  // Integrates from time() to exactly t_end (> time()). `step` (the coupling
  // step) only labels errors.
  virtual void advance_to(double t_end, long step) = 0;
  // Restarts from (t0, y0), e.g. at a checkpoint or after an external change of the state.
  virtual void reinit(double t0, const std::vector<double>& y0) = 0;
  virtual double time() const = 0;
  virtual const double* state() const = 0;
  std::vector<double> state_vector() const;
  // Counts since construction, over every reinit.
  virtual IntegratorStats stats() const = 0;
  // Restart: right after reinit(), the counts go on from `before` (the
  // stats() of the run this one continues).
  virtual void continue_counts(const IntegratorStats& before) = 0;
  // "CVODE" or the DIRK's name, for the log.
  virtual std::string name() const = 0;
  virtual int size() const = 0;
};

// The checks every integrator makes: a start state and tolerances of the
// system's size (std::invalid_argument), an end time after the current one
// (IntegratorError with `flag`, the solver's name for ill input).
void check_start(const OdeSystem& system, const std::vector<double>& y0, const std::vector<double>& absolute_tolerance,
                 const std::string& who);
void check_end_time(double t, double t_end, long step, const std::string& who, const std::string& flag);

inline std::vector<double> OdeIntegrator::state_vector() const {
  const double* y = state();
  return std::vector<double>(y, y + size());
}

}  // namespace cosim::structure
