#include "cosim/coupler/load_interpolation.hpp"

#include "cosim/coupler/participant.hpp"

namespace cosim {

LoadInterpolation::LoadInterpolation(const ImplicitSettings& settings)
    : linear_(settings.linear_loads), end_weight_(settings.end_load_weight) {}

void LoadInterpolation::install(StructureAdapter& solver) const {
  if (linear_ && !solver.can_interpolate_loads())
    throw CouplingError(proto::ErrorCode::SolverFailure,
                        "coupling.implicit.load_interpolation \"linear\": this structure solver can only hold its "
                        "loads constant over a window");
}

InterfaceLoads LoadInterpolation::window_loads(InterfaceLoads at_end) {
  last_ = at_end.dp;
  if (linear_) {
    at_end.dp_start = start_;
  } else if (start_.size() == at_end.dp.size()) {  // the first window holds its loads
    for (std::size_t i = 0; i < at_end.dp.size(); ++i)
      at_end.dp[i] = end_weight_ * at_end.dp[i] + (1.0 - end_weight_) * start_[i];
  }
  return at_end;
}

void LoadInterpolation::window_closed(const InterfaceState&, const InterfaceState&, double) { start_ = last_; }

void LoadInterpolation::archive(StateArchive& a) {
  auto s = a.scope("load_interpolation");
  a.field("window_start_dp_pa", start_);
}

std::unique_ptr<LoadPart> make_load_interpolation(const ImplicitSettings& settings) {
  if (!settings.linear_loads && !(settings.end_load_weight < 1.0)) return nullptr;
  return std::make_unique<LoadInterpolation>(settings);
}

}  // namespace cosim
