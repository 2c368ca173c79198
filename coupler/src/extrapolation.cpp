#include "cosim/coupler/extrapolation.hpp"

namespace cosim {

LoadsExtrapolation::LoadsExtrapolation(int order, bool from_accepted) : order_(order), from_accepted_(from_accepted) {}

std::vector<double> LoadsExtrapolation::first_iterate(const std::vector<double>& dp, double dt) const {
  std::vector<double> x = dp;
  const bool has_one = order_ >= 1 && dp_before_.size() == dp.size();
  const bool has_two = order_ >= 2 && has_one && dp_before2_.size() == dp.size();
  if (has_two) {
    // Lagrange weights of the window starts -(h1 + h2), -h1, 0 at +dt.
    const double h1 = dt_before_, h2 = dt_before2_;
    const double w_now = (dt + h1 + h2) * (dt + h1) / ((h1 + h2) * h1);
    const double w_before = -(dt + h1 + h2) * dt / (h1 * h2);
    const double w_before2 = (dt + h1) * dt / (h2 * (h1 + h2));
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = w_now * dp[i] + w_before * dp_before_[i] + w_before2 * dp_before2_[i];
  } else if (has_one) {
    const double ratio = dt / dt_before_;
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += ratio * (dp[i] - dp_before_[i]);
  }
  if (from_accepted_ && accepted_.size() == dp.size())
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += accepted_[i] - dp[i];
  return x;
}

void LoadsExtrapolation::archive(StateArchive& a) {
  auto s = a.scope("extrapolation");
  a.field("dp_before_pa", dp_before_);
  a.field("dt_before_s", dt_before_);
  // Written since order 2; a state file from before has only the entries above.
  if (a.saving() || a.has("dp_before2_pa")) {
    a.field("dp_before2_pa", dp_before2_);
    a.field("dt_before2_s", dt_before2_);
  }
  if (a.saving() || a.has("accepted_pa")) a.field("accepted_pa", accepted_);
}

void LoadsExtrapolation::window_closed(const std::vector<double>& dp, double dt, const std::vector<double>& accepted) {
  if (from_accepted_) accepted_ = accepted;
  if (order_ >= 2) dp_before2_ = dp_before_, dt_before2_ = dt_before_;
  if (order_ >= 1) dp_before_ = dp, dt_before_ = dt;
}

}  // namespace cosim
