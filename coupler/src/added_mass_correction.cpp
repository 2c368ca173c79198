#include "cosim/coupler/added_mass_correction.hpp"

#include "cosim/coupler/participant.hpp"

#include <algorithm>
#include <cmath>

namespace cosim {

void node_normals(const InterfaceState& s, std::vector<double>& nx, std::vector<double>& ny) {
  const std::size_t n = s.size();
  nx.assign(n, 0.0);
  ny.assign(n, 1.0);
  for (std::size_t i = 0; i < n && n >= 2; ++i) {
    std::size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, n - 1);
    double tx = s.x[b] - s.x[a], ty = s.y[b] - s.y[a], length = std::hypot(tx, ty);
    if (length > 0) nx[i] = -ty / length, ny[i] = tx / length;
  }
}

std::vector<double> normal_acceleration(const InterfaceState& before, const InterfaceState& after, double dt) {
  std::vector<double> nx, ny, a(after.size(), 0.0);
  node_normals(after, nx, ny);
  for (std::size_t i = 0; i < a.size(); ++i)
    a[i] = ((after.u[i] - before.u[i]) * nx[i] + (after.v[i] - before.v[i]) * ny[i]) / dt;
  return a;
}

AddedMassCorrection::AddedMassCorrection(const AddedMassSettings& settings, std::size_t n)
    : mass_per_area_(n, settings.mass_per_area), acceleration_(n, 0.0) {}

void AddedMassCorrection::install(StructureAdapter& solver) const {
  if (!solver.can_add_interface_mass())
    throw CouplingError(proto::ErrorCode::SolverFailure,
                        "coupling.added_mass: this structure solver cannot carry an interface added mass");
  solver.set_interface_added_mass(mass_per_area_);
}

InterfaceLoads AddedMassCorrection::window_loads(InterfaceLoads iterate) {
  for (std::size_t i = 0; i < iterate.dp.size(); ++i) iterate.dp[i] += mass_per_area_[i] * acceleration_[i];
  return iterate;
}

void AddedMassCorrection::window_closed(const InterfaceState& start, const InterfaceState& end, double dt) {
  acceleration_ = normal_acceleration(start, end, dt);
}

void AddedMassCorrection::archive(StateArchive& a) {
  auto s = a.scope("added_mass");
  a.field("normal_acceleration_m_s2", acceleration_);
}

std::unique_ptr<LoadPart> make_added_mass_correction(const AddedMassSettings& settings, std::size_t n) {
  if (!settings.enabled) return nullptr;
  return std::make_unique<AddedMassCorrection>(settings, n);
}

}  // namespace cosim
