// Parsing of the "fluid" section, see fluid_settings.hpp.
#include "cosim/flow/fluid_settings.hpp"

#include <algorithm>
#include <cmath>

namespace cosim::flow {

namespace {
// "porosity": the cloth's rated permeability (docs/fluid.md, "Porous canopy").
PorousLaw parse_porosity(const Config& c) {
  if (c.json().empty()) return {};
  const bool quadratic = c.string_or("law", "linear", {"linear", "quadratic"}) == "quadratic";
  const double flow = c.real("rated_flow_m_per_s", Bounds::non_negative());
  const double dp = c.real_or("rated_pressure_difference_pa", 124.54, Bounds::positive());
  double fraction = 0.0;
  if (quadratic) fraction = c.real("quadratic_fraction", {0.0, 1.0, false, true});
  else if (c.has("quadratic_fraction"))
    throw c.error("quadratic_fraction", "applies to \"law\": \"quadratic\" only");
  return porous_law_from_rating(flow, dp, fraction);
}
}  // namespace

FluidSettings parse_fluid_settings(const Config& c, ParticipantAir& air) {
  // The defaults are the structs' (fluid_settings.hpp, ale_solver.hpp, pressure_solver.hpp): one source.
  const FluidSettings defaults;
  FluidSettings s;
  s.geometry = c.string_or("geometry", "axisymmetric", {"axisymmetric", "planar"}) == "planar" ? Geometry::Planar
                                                                                               : Geometry::Axisymmetric;
  s.flow.density = air.density(c, "density_kg_per_m3");
  // Without an "air" section and the fluid's own key, the fluid's default
  // 1.5e-5 m^2/s (not the standard sea level's 1.4607e-5), the value of the cases in configs/.
  s.flow.kinematic_viscosity = air.kinematic_viscosity(c, "kinematic_viscosity_m2_per_s", 1.5e-5);
  s.flow.max_speed = c.real_or("max_speed_m_per_s", defaults.flow.max_speed, Bounds::positive());
  s.flow.predictor =
      c.string_or("predictor", "heun", {"heun", "implicit"}) == "implicit" ? Predictor::Implicit : Predictor::Heun;
  // Heun is stable to about CFL 1 (bounded to 0.5); the implicit predictor at any
  // CFL number, with the accuracy of a first-order step of that size.
  const bool implicit = s.flow.predictor == Predictor::Implicit;
  s.cfl = c.real_or("cfl", defaults.cfl, {0.0, implicit ? 50.0 : 2.0, true, false});
  // Read (and checked) with either predictor, so that a case can switch with one --set.
  Config im = c.optional_section("implicit");
  s.flow.implicit_tolerance = im.real_or("tolerance", defaults.flow.implicit_tolerance, {0.0, 1e-1, true, false});
  s.flow.implicit_max_sweeps =
      static_cast<int>(im.integer_or("max_sweeps", defaults.flow.implicit_max_sweeps, 2, 100000));
  s.flow.implicit_max_corrections =
      static_cast<int>(im.integer_or("max_corrections", defaults.flow.implicit_max_corrections, 1, 1000));
  // docs/fluid.md, "Time scheme": BDF2 is implicit in the momentum, so it runs with the implicit predictor.
  s.flow.time_scheme =
      c.string_or("time_scheme", "euler", {"euler", "bdf2"}) == "bdf2" ? TimeScheme::Bdf2 : TimeScheme::Euler;
  if (s.flow.time_scheme == TimeScheme::Bdf2 && !implicit)
    throw c.error("time_scheme", "\"bdf2\" needs \"predictor\": \"implicit\" (BDF2 is implicit in the momentum)");
  // docs/fluid.md, "Turbulence": laminar, or the Spalart–Allmaras model of the separated wake.
  s.flow.turbulence.model = c.string_or("turbulence", "none", {"none", "spalart_allmaras"}) == "spalart_allmaras"
                                ? TurbulenceModel::SpalartAllmaras
                                : TurbulenceModel::None;
  s.flow.turbulence.freestream_ratio =
      c.real_or("turbulence_freestream_ratio", defaults.flow.turbulence.freestream_ratio, {0.0, 1e4, false, true});
  s.dt_max_s = c.real_or("dt_max_s", defaults.dt_max_s, Bounds::positive());
  if (c.has("reference_area_m2")) s.reference_area_m2 = c.real("reference_area_m2", Bounds::positive());
  s.reference_speed_m_per_s =
      c.real_or("reference_speed_m_per_s", defaults.reference_speed_m_per_s, Bounds::positive());
  s.snapshot_times_s = c.has("snapshot_times_s") ? c.reals("snapshot_times_s", Bounds::non_negative())
                                                 : std::vector<double>{0.4, 0.8, 1.2, 1.6, 2.0, 2.4};
  for (std::size_t k = 1; k < s.snapshot_times_s.size(); ++k)
    if (!(s.snapshot_times_s[k] > s.snapshot_times_s[k - 1]))
      throw c.error("snapshot_times_s." + std::to_string(k), "times must be strictly increasing");
  if (c.has("snapshot_every_s")) s.snapshot_every_s = c.real("snapshot_every_s", Bounds::positive());
  s.conservative_pressure_mapping =
      c.string_or("pressure_mapping", "conservative", {"conservative", "interpolation"}) == "conservative";
  s.pressure_mapping_degree =
      static_cast<int>(c.integer_or("pressure_mapping_degree", defaults.pressure_mapping_degree, 1, 7));
  if (s.conservative_pressure_mapping && c.has("pressure_mapping_degree"))
    throw c.error("pressure_mapping_degree",
                  "applies to \"pressure_mapping\": \"interpolation\" only (the "
                  "conservative mapping uses grid.interpolation_degree)");
  Config p = c.optional_section("pressure");
  std::string method = p.string_or("method", "multigrid", {"multigrid", "incomplete_cholesky"});
  s.flow.pressure.method =
      method == "multigrid" ? PressureMethod::ConjugateGradientMultigrid : PressureMethod::ConjugateGradientIC;
  s.flow.pressure.tolerance = p.real_or("tolerance", defaults.flow.pressure.tolerance, {0.0, 1e-2, true, false});
  s.flow.pressure.max_iterations =
      static_cast<int>(p.integer_or("max_iterations", defaults.flow.pressure.max_iterations, 1, 100000));
  s.flow.nonorthogonal_pressure = p.boolean_or("nonorthogonal_correction", defaults.flow.nonorthogonal_pressure);
  s.grid = grid::parse(c.section("grid"));
  s.polar_grid = c.string_or("grid_generator", "elliptic", {"elliptic", "polar"}) == "polar";
  if (s.polar_grid && s.grid.body != grid::BodyKind::Solid)
    throw c.error("grid_generator", "\"polar\" needs grid.body = \"solid\"");
  s.porosity = parse_porosity(c.optional_section("porosity"));
  // Threads of the kernels (docs/fluid.md, "Threads"): 1, the default, is the serial solver bit for bit.
  s.threads = static_cast<int>(c.integer_or("threads", defaults.threads, 0, 1024));
  if (s.porosity.porous() && s.grid.body != grid::BodyKind::ThinShell)
    throw c.error("porosity", "a porous wall needs grid.body = \"thin_shell\" (the fabric between its two surfaces)");
  return s;
}

std::vector<double> snapshot_schedule(const FluidSettings& s, double t_start, double t_end) {
  std::vector<double> times = s.snapshot_times_s;
  if (s.snapshot_every_s) {
    const double e = *s.snapshot_every_s;
    for (long k = static_cast<long>(std::ceil(t_start / e - 1e-9)); k * e <= t_end + 1e-9 * e; ++k)
      times.push_back(k * e);
  }
  std::sort(times.begin(), times.end());
  const double close = 1e-9 * s.snapshot_every_s.value_or(0.0);
  times.erase(std::unique(times.begin(), times.end(), [&](double a, double b) { return b - a <= close; }), times.end());
  return times;
}

}  // namespace cosim::flow
