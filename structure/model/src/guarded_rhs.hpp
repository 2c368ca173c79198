// What both SUNDIALS integrators need around the system's RHS: a call that
// keeps an exception of the model for the error message (SUNDIALS is C and
// must not be unwound through) and tells a non-finite value (recoverable: a
// smaller step may avoid it) from a failure; and the error handler that keeps
// SUNDIALS's own last message.
#pragma once

#include "cosim/structure/ode_integrator.hpp"

#include <exception>
#include <string>

namespace cosim::structure {

class GuardedRhs {
 public:
  explicit GuardedRhs(OdeSystem& system) : system_(system), n_(system.size()) {}
  // f = f(t, y); returns 0, 1 (a non-finite value) or -1 (the model threw).
  int operator()(double t, const double* y, double* f);
  // Before each integration: forget the last failure and message.
  void clear();
  // Why the last integration failed: ": the model raised: ..." or SUNDIALS's message.
  std::string reason() const;
  // Throws IntegratorError when a SUNDIALS call failed (flag < 0), naming the
  // call, the flag (`flag_name`: the solver's Get*ReturnFlagName) and reason().
  template <class FlagName>
  void check(int flag, const char* call, FlagName flag_name) const {
    if (flag < 0) throw IntegratorError(std::string(call) + " failed: " + flag_name(flag) + reason(), flag_name(flag));
  }
  // A SUNDIALS error handler (ARKErrHandlerFn, CVErrHandlerFn); user: this.
  static void error_handler(int code, const char* module, const char* function, char* msg, void* user);

 private:
  OdeSystem& system_;
  int n_;
  std::exception_ptr failure_;
  std::string message_;
};

// A flag's name as SUNDIALS's Get*ReturnFlagName gives it (a malloc'ed
// string, freed here), or `unknown` for none.
std::string take_flag_name(char* name, const char* unknown);

}  // namespace cosim::structure
