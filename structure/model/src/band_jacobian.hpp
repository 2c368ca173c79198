// The band Jacobian df/dy of an OdeSystem by forward differences, shared by
// the CVODE and the DIRK integrators. Columns spaced by the full bandwidth
// share one RHS evaluation (CVODE's grouping, Curtis-Powell-Reid), except the
// columns whose influence reaches outside the band, which are perturbed alone:
// perturbed together with others they would corrupt entries inside the band.
// The increment of column j is max(sqrt(eps) |y_j|, 1000 |h| eps n ||f||_w / w_j)
// (CVODE's choice, the weighted norm with the integrator's error weights w).
#pragma once

#include "cosim/structure/ode_integrator.hpp"

#include <sundials/sundials_matrix.h>

#include <functional>
#include <vector>

namespace cosim::structure {

// Evaluates f(t, y) into f; returns 0, or the RHS wrapper's flag (> 0
// recoverable, < 0 not), which the Jacobian returns at once.
using RhsCall = std::function<int(const double* y, double* f)>;

class BandJacobian {
 public:
  explicit BandJacobian(const OdeSystem& system);
  // J (a SUNBandMatrix of the system's bandwidths) at state y (restored on
  // return) with f0 = f(t, y); weights: the error weights; h: the step size.
  int evaluate(const RhsCall& rhs, double* y, const double* f0, const double* weights, double h, SUNMatrix J);
  long rhs_evals() const { return rhs_evals_; }

 private:
  int n_, mu_, ml_;
  std::vector<bool> out_of_band_;
  std::vector<double> inc_, saved_, f1_;
  long rhs_evals_ = 0;
};

}  // namespace cosim::structure
