// The "structure" section of the case file. Keys and defaults: docs/structure.md.
#include "cosim/structure/parameters.hpp"

#include "cosim/structure/initial_shape.hpp"

#include <cmath>
#include <stdexcept>

namespace cosim::structure {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The system's motion at t_start: every node moves with one axial velocity
// (a deployment at line stretch); a towed payload keeps its tow velocity. A
// held support cannot move, and a towed start at another speed than the tow
// would be two contradictory starting states.
void parse_starting_motion(const Config& c, MsdParameters& p) {
  const Bounds speed{-1e3, 1e3, true, true};  // [m/s], subsonic
  if (p.support == Support::towed) {
    p.tow_velocity = c.real("tow_velocity_m_per_s", speed);
    p.initial_velocity = c.real_or("initial_velocity_m_per_s", p.tow_velocity, speed);
    if (p.initial_velocity != p.tow_velocity)
      throw c.error("initial_velocity_m_per_s", "a towed system starts at the tow velocity (tow_velocity_m_per_s = " +
                                                    std::to_string(p.tow_velocity) + " m/s); leave this key out");
    return;
  }
  if (c.has("tow_velocity_m_per_s")) throw c.error("tow_velocity_m_per_s", "applies to \"support\": \"towed\" only");
  p.initial_velocity = c.real_or("initial_velocity_m_per_s", 0.0, speed);
  if (p.support != Support::released && p.initial_velocity != 0.0)
    throw c.error("initial_velocity_m_per_s",
                  "a held support (apex_fixed, payload_fixed) starts at rest; use "
                  "\"support\": \"released\" or \"towed\"");
}

// The integrator: the tolerances serve both methods (CVODE's error control,
// the DIRK's Newton convergence test); the other keys belong to one method.
void parse_integrator(const Config& integ, IntegratorSettings& it) {
  const Bounds pos = Bounds::positive(), nonneg = Bounds::non_negative();
  const std::string method = integ.string_or("method", "cvode", {"cvode", "rk2", "rk3", "trbdf2", "esdirk3"});
  using M = IntegratorSettings::Method;
  it.method = method == "rk2"       ? M::rk2
              : method == "rk3"     ? M::rk3
              : method == "trbdf2"  ? M::trbdf2
              : method == "esdirk3" ? M::esdirk3
                                    : M::cvode;
  it.relative_tolerance = integ.real_or("relative_tolerance", 1e-6, {1e-14, 1e-2, false, false});
  it.position_tolerance = integ.real_or("position_tolerance_m", 1e-7, pos);
  it.velocity_tolerance = integ.real_or("velocity_tolerance_m_per_s", 1e-5, pos);
  if (it.method == IntegratorSettings::Method::cvode) {
    for (const char* key : {"substeps_per_coupling_step", "max_substep_s", "newton_iterations_per_stage"})
      if (integ.has(key))
        throw integ.error(key,
                          "applies to a fixed-step method (\"rk2\", \"rk3\", \"trbdf2\", \"esdirk3\") only; "
                          "CVODE chooses its own steps");
    it.linear_solver = integ.string_or("linear_solver", "band", {"band", "dense"}) == "dense"
                           ? IntegratorSettings::LinearSolver::dense
                           : IntegratorSettings::LinearSolver::band;
    it.max_steps = integ.integer_or("max_steps_per_coupling_step", 20000, 10, 100000000);
    it.max_order = static_cast<int>(integ.integer_or("max_order", 5, 1, 5));
    it.max_step = integ.real_or("max_step_s", 0.0, nonneg);
    return;
  }
  for (const char* key : {"max_steps_per_coupling_step", "max_order", "max_step_s"})
    if (integ.has(key)) throw integ.error(key, "applies to \"method\": \"cvode\" only");
  it.linear_solver = IntegratorSettings::LinearSolver::band;
  (void)integ.string_or("linear_solver", "band", {"band"});  // the fixed-step methods solve with the band solver
  if (integ.has("substeps_per_coupling_step") && integ.has("max_substep_s"))
    throw integ.error("max_substep_s", "give either substeps_per_coupling_step or max_substep_s, not both");
  if (integ.has("substeps_per_coupling_step")) {
    it.substeps = static_cast<int>(integ.integer_or("substeps_per_coupling_step", 1, 1, 100000));
    it.max_substep = 0.0;
  } else {
    it.max_substep = integ.real_or("max_substep_s", it.max_substep, {0.0, 1.0, true, true});
  }
  const bool implicit = it.method == M::trbdf2 || it.method == M::esdirk3;
  if (!implicit && integ.has("newton_iterations_per_stage"))
    throw integ.error("newton_iterations_per_stage", "applies to an implicit method (\"trbdf2\", \"esdirk3\") only");
  it.newton_iterations = static_cast<int>(integ.integer_or("newton_iterations_per_stage", 0, 0, 20));
}
}  // namespace

MsdParameters parse_msd_parameters(const Config& c, ParticipantAir& air) {
  const Bounds pos = Bounds::positive(), nonneg = Bounds::non_negative();
  MsdParameters p;
  p.gores = static_cast<int>(c.integer("gores", 3, 1000));
  p.constructed_diameter = c.real("constructed_diameter_m", pos);
  p.canopy_nodes = static_cast<int>(c.integer_or("canopy_nodes", 25, 3, 10000));
  p.line_nodes = static_cast<int>(c.integer_or("line_nodes", 15, 0, 10000));
  p.line_length = c.real("line_length_m", pos);

  p.payload_mass = c.real("payload_mass_kg", pos);
  p.fabric_areal_density = c.real("fabric_areal_density_kg_per_m2", pos);
  p.radial_linear_density = c.real_or("radial_linear_density_kg_per_m", 0.0, nonneg);
  p.line_linear_density = c.real("line_linear_density_kg_per_m", pos);

  p.fabric_stiffness = c.real("fabric_stiffness_n_per_m", pos);
  p.radial_stiffness = c.real_or("radial_stiffness_n", 0.0, nonneg);
  p.line_stiffness = c.real("line_stiffness_n", pos);
  p.meridional_damping_time = c.real_or("meridional_damping_time_s", 0.0, nonneg);
  p.line_damping_time = c.real_or("line_damping_time_s", 0.0, nonneg);
  p.damper_onset_strain = c.real_or("damper_onset_strain", 1e-4, Bounds::closed(0.0, 0.1));
  p.normal_damping = c.real_or("normal_damping_n_s_per_m3", 0.0, nonneg);

  p.line_diameter = c.real_or("line_diameter_m", 0.0, nonneg);
  p.line_drag_coefficient = c.real_or("line_drag_coefficient", 0.0, nonneg);
  p.payload_drag_area = c.real_or("payload_drag_area_m2", 0.0, nonneg);
  p.air_density = air.density(c, "air_density_kg_per_m3", nonneg);
  p.gravity = c.real_or("gravity_m_per_s2", 9.80665, nonneg);

  const std::string support = c.string_or("support", "released", {"released", "apex_fixed", "payload_fixed", "towed"});
  p.support = support == "apex_fixed"      ? Support::apex_fixed
              : support == "payload_fixed" ? Support::payload_fixed
              : support == "towed"         ? Support::towed
                                           : Support::released;
  parse_starting_motion(c, p);

  const Config shape = c.section("initial_shape");
  const std::string kind = shape.string("kind", {"cone_cap", "hanging"});
  std::string angle_key;
  if (kind == "hanging") {
    p.initial_shape.kind = InitialShapeSpec::Kind::hanging;
    angle_key = "canopy_angle_deg";
    p.initial_shape.canopy_angle = shape.real(angle_key, Bounds::closed(0.0, 90.0)) * kDeg;
  } else {
    p.initial_shape.kind = InitialShapeSpec::Kind::cone_cap;
    angle_key = "line_angle_deg";
    p.initial_shape.line_angle = shape.real(angle_key, {0.0, 90.0, true, true}) * kDeg;
    p.initial_shape.cone_angle =
        shape.real_or("cone_angle_deg", p.initial_shape.line_angle / kDeg, {-60.0, 80.0, true, true}) * kDeg;
  }

  parse_integrator(c.optional_section("integrator"), p.integrator);

  try {
    (void)initial_shape(p);
  } catch (const std::invalid_argument& e) {
    throw shape.error(angle_key, e.what());
  }
  return p;
}

}  // namespace cosim::structure
