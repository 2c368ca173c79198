#include "load_interpolation.hpp"

#include "cosim/coupler/participant.hpp"

namespace cosim {

LoadInterpolation::LoadInterpolation(const CouplingSettings& settings)
    : linear_(settings.scheme == "implicit" && settings.implicit.linear_loads),
      end_weight_(settings.scheme == "implicit" ? settings.implicit.end_load_weight : 1.0) {}

void LoadInterpolation::check(const StructureAdapter& solver) const {
  if (linear_ && !solver.can_interpolate_loads())
    throw CouplingError(proto::ErrorCode::SolverFailure,
                        "coupling.implicit.load_interpolation \"linear\": this structure solver can only hold its "
                        "loads constant over a window");
}

InterfaceLoads LoadInterpolation::window_loads(InterfaceLoads at_end) {
  if (!keeps_window_start()) return at_end;
  last_ = at_end.dp;
  if (linear_) {
    at_end.dp_start = start_;
  } else if (start_.size() == at_end.dp.size()) {  // the first window holds its loads
    for (std::size_t i = 0; i < at_end.dp.size(); ++i)
      at_end.dp[i] = end_weight_ * at_end.dp[i] + (1.0 - end_weight_) * start_[i];
  }
  return at_end;
}

void LoadInterpolation::window_closed() {
  if (keeps_window_start()) start_ = last_;
}

void LoadInterpolation::archive(StateArchive& a) {
  if (!keeps_window_start()) return;
  auto s = a.scope("load_interpolation");
  a.field("window_start_dp_pa", start_);
}

}  // namespace cosim
