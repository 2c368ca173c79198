#include "extrapolation.hpp"

namespace cosim {

LoadsExtrapolation::LoadsExtrapolation(int order) : order_(order) {}

std::vector<double> LoadsExtrapolation::first_iterate(const std::vector<double>& dp, double dt) const {
  std::vector<double> x = dp;
  if (order_ == 1 && dp_before_.size() == dp.size()) {
    const double ratio = dt / dt_before_;
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += ratio * (dp[i] - dp_before_[i]);
  }
  return x;
}

void LoadsExtrapolation::archive(StateArchive& a) {
  auto s = a.scope("extrapolation");
  a.field("dp_before_pa", dp_before_);
  a.field("dt_before_s", dt_before_);
}

void LoadsExtrapolation::window_closed(const std::vector<double>& dp, double dt) {
  if (order_ == 1) dp_before_ = dp, dt_before_ = dt;
}

}  // namespace cosim
