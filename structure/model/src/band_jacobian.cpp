// The difference band Jacobian; see band_jacobian.hpp.
#include "band_jacobian.hpp"

#include <sundials/sundials_types.h>
#include <sunmatrix/sunmatrix_band.h>

#include <algorithm>
#include <cmath>

namespace cosim::structure {

BandJacobian::BandJacobian(const OdeSystem& system)
    : n_(system.size()),
      mu_(system.upper_bandwidth()),
      ml_(system.lower_bandwidth()),
      out_of_band_(n_, false),
      inc_(n_),
      saved_(n_),
      f1_(n_) {
  for (int j : system.out_of_band_columns())
    if (j >= 0 && j < n_) out_of_band_[j] = true;
}

int BandJacobian::evaluate(const RhsCall& rhs, double* y, const double* f0, const double* w, double h, SUNMatrix J) {
  const double srur = std::sqrt(UNIT_ROUNDOFF);
  double fnorm = 0.0;  // weighted RMS norm of f0
  for (int i = 0; i < n_; ++i) fnorm += (f0[i] * w[i]) * (f0[i] * w[i]);
  fnorm = std::sqrt(fnorm / n_);
  const double min_inc = fnorm != 0.0 ? 1000.0 * std::abs(h) * UNIT_ROUNDOFF * n_ * fnorm : 1.0;
  SUNMatZero(J);
  auto evaluate_and_store = [&](const std::vector<int>& cols) -> int {
    for (int j : cols) {
      saved_[j] = y[j];
      inc_[j] = std::max(srur * std::abs(y[j]), min_inc / w[j]);
      y[j] += inc_[j];
    }
    const int r = rhs(y, f1_.data());
    ++rhs_evals_;
    for (int j : cols) y[j] = saved_[j];
    if (r != 0) return r;
    for (int j : cols) {
      realtype* col = SUNBandMatrix_Column(J, j);
      const int i1 = std::max(0, j - mu_), i2 = std::min(n_ - 1, j + ml_);
      for (int i = i1; i <= i2; ++i) SM_COLUMN_ELEMENT_B(col, i, j) = (f1_[i] - f0[i]) / inc_[j];
    }
    return 0;
  };
  const int width = mu_ + ml_ + 1;
  std::vector<int> cols;
  int result = 0;
  for (int g = 0; g < std::min(width, n_) && result == 0; ++g) {
    cols.clear();
    for (int j = g; j < n_; j += width)
      if (!out_of_band_[j]) cols.push_back(j);
    if (!cols.empty()) result = evaluate_and_store(cols);
  }
  for (int j = 0; j < n_ && result == 0; ++j)
    if (out_of_band_[j]) result = evaluate_and_store({j});
  return result;
}

}  // namespace cosim::structure
