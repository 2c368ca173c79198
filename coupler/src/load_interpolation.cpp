#include "load_interpolation.hpp"

#include "cosim/coupler/participant.hpp"

namespace cosim {

LoadInterpolation::LoadInterpolation(const CouplingSettings& settings)
    : linear_(settings.scheme == "implicit" && settings.implicit.linear_loads) {}

void LoadInterpolation::check(const StructureAdapter& solver) const {
  if (linear_ && !solver.can_interpolate_loads())
    throw CouplingError(proto::ErrorCode::SolverFailure,
                        "coupling.implicit.load_interpolation \"linear\": this structure solver can only hold its "
                        "loads constant over a window");
}

InterfaceLoads LoadInterpolation::window_loads(InterfaceLoads at_end) {
  if (!linear_) return at_end;
  last_ = at_end.dp;
  at_end.dp_start = start_;
  return at_end;
}

void LoadInterpolation::window_closed() {
  if (linear_) start_ = last_;
}

void LoadInterpolation::archive(StateArchive& a) {
  if (!linear_) return;
  auto s = a.scope("load_interpolation");
  a.field("window_start_dp_pa", start_);
}

}  // namespace cosim
