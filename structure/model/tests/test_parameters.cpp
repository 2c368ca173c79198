// The "structure" section: values, defaults, and errors that name the JSON path.
#include "cosim/structure/msd_model.hpp"
#include "cosim/structure/parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cosim;
using namespace cosim::structure;

namespace {
nlohmann::json c9_section() {
  return nlohmann::json::parse(R"({
    "gores": 28, "constructed_diameter_m": 4.2672, "canopy_nodes": 25, "line_nodes": 15,
    "line_length_m": 3.6576, "payload_mass_kg": 19.277676,
    "fabric_areal_density_kg_per_m2": 0.0373, "radial_linear_density_kg_per_m": 0.0016,
    "line_linear_density_kg_per_m": 0.0016, "fabric_stiffness_n_per_m": 3.0e4,
    "radial_stiffness_n": 1400, "line_stiffness_n": 1400,
    "meridional_damping_time_s": 2e-4, "line_damping_time_s": 2e-4, "normal_damping_n_s_per_m3": 5,
    "line_diameter_m": 0.0016, "line_drag_coefficient": 1.2,
    "initial_shape": {"kind": "cone_cap", "line_angle_deg": 15},
    "integrator": {"relative_tolerance": 1e-6}
  })");
}

std::string error_path(nlohmann::json section) {
  nlohmann::json doc{{"structure", section}};
  try {
    const Config c = Config::from_json(doc);
    ParticipantAir air(CaseAir::parse(c));
    parse_msd_parameters(c.section("structure"), air);
    c.section("structure").check_unknown();
  } catch (const ConfigError& e) {
    return e.path();
  }
  return "";
}
}  // namespace

TEST(Parameters, ReadsTheC9Section) {
  nlohmann::json doc{{"structure", c9_section()}};
  const Config c = Config::from_json(doc);
  ParticipantAir air(CaseAir::parse(c));
  const MsdParameters p = parse_msd_parameters(c.section("structure"), air);
  EXPECT_NO_THROW(c.section("structure").check_unknown());
  EXPECT_EQ(p.gores, 28);
  EXPECT_DOUBLE_EQ(p.canopy_radial_length(), 2.1336);
  EXPECT_NEAR(p.initial_shape.cone_angle, 15 * M_PI / 180, 1e-15);  // defaults to the line angle
  EXPECT_EQ(p.support, Support::released);
  EXPECT_EQ(p.integrator.linear_solver, IntegratorSettings::LinearSolver::band);
  const MsdModel m(p);
  EXPECT_EQ(m.size(), 4 * (25 + 15));
  EXPECT_NEAR(m.node_mass().back(), 19.277676 / 28 + 0.5 * 0.0016 * 3.6576 / 16, 1e-12);
}

TEST(Parameters, ErrorsNameTheJsonPath) {
  auto with = [](const std::string& key, nlohmann::json value) {
    auto s = c9_section();
    s[key] = value;
    return s;
  };
  EXPECT_EQ(error_path(with("payload_mass_kg", -1.0)), "structure.payload_mass_kg");
  EXPECT_EQ(error_path(with("gores", 2.5)), "structure.gores");
  EXPECT_EQ(error_path(with("support", "ceiling")), "structure.support");
  EXPECT_EQ(error_path(with("line_stifness_n", 1.0)), "structure.line_stifness_n");
  auto s = c9_section();
  s["initial_shape"]["line_angle_deg"] = 60.0;  // no room for the cap
  EXPECT_EQ(error_path(s), "structure.initial_shape.line_angle_deg");
  s = c9_section();
  s.erase("line_length_m");
  EXPECT_EQ(error_path(s), "structure.line_length_m");
  s = c9_section();
  s["integrator"]["linear_solver"] = "klu";
  EXPECT_EQ(error_path(s), "structure.integrator.linear_solver");
}

TEST(Parameters, StartingMotionIsConsistent) {
  auto s = c9_section();
  s["support"] = "towed";
  EXPECT_EQ(error_path(s), "structure.tow_velocity_m_per_s");  // towed needs its speed
  s["tow_velocity_m_per_s"] = -30.0;
  EXPECT_EQ(error_path(s), "");
  s["initial_velocity_m_per_s"] = -25.0;  // a towed payload starts at the tow speed
  EXPECT_EQ(error_path(s), "structure.initial_velocity_m_per_s");
  s["initial_velocity_m_per_s"] = -30.0;
  EXPECT_EQ(error_path(s), "");
  s = c9_section();
  s["tow_velocity_m_per_s"] = -30.0;  // only with "towed"
  EXPECT_EQ(error_path(s), "structure.tow_velocity_m_per_s");
  s = c9_section();
  s["support"] = "apex_fixed";
  s["initial_velocity_m_per_s"] = -1.0;  // a held support starts at rest
  EXPECT_EQ(error_path(s), "structure.initial_velocity_m_per_s");
  s = c9_section();
  s["initial_velocity_m_per_s"] = -1e6;
  EXPECT_EQ(error_path(s), "structure.initial_velocity_m_per_s");
  s["initial_velocity_m_per_s"] = -30.0;
  const Config c = Config::from_json(nlohmann::json{{"structure", s}});
  ParticipantAir air(CaseAir::parse(c));
  const MsdParameters p = parse_msd_parameters(c.section("structure"), air);
  EXPECT_EQ(p.initial_velocity, -30.0);
  EXPECT_EQ(p.support, Support::released);
}

// The drag's air density is the case's air: 1.225 kg/m^3 without an "air"
// section (today's default), the standard atmosphere's at an altitude
// (Table I: 0.90925 kg/m^3 at 3000 m), and the deprecated
// air_density_kg_per_m3 must agree with the section.
TEST(Parameters, AirDensityIsTheCaseAir) {
  {
    const Config c = Config::from_json(nlohmann::json{{"structure", c9_section()}});
    ParticipantAir air(CaseAir::parse(c));
    EXPECT_EQ(parse_msd_parameters(c.section("structure"), air).air_density, 1.225);
  }
  {
    const Config c = Config::from_json(nlohmann::json{{"air", {{"altitude_m", 3000}}}, {"structure", c9_section()}});
    ParticipantAir air(CaseAir::parse(c));
    EXPECT_NEAR(parse_msd_parameters(c.section("structure"), air).air_density, 0.90925, 0.5e-5);
  }
  auto section = c9_section();
  section["air_density_kg_per_m3"] = 1.225;
  const Config c = Config::from_json(nlohmann::json{{"air", {{"altitude_m", 3000}}}, {"structure", section}});
  ParticipantAir air(CaseAir::parse(c));
  try {
    parse_msd_parameters(c.section("structure"), air);
    ADD_FAILURE() << "an air density disagreeing with the air section was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "structure.air_density_kg_per_m3");
  }
}

// The integrator keys: the method's own keys read, another method's keys refused.
TEST(Parameters, IntegratorKeysBelongToTheirMethod) {
  nlohmann::json s = c9_section();
  s["integrator"]["method"] = "rk2";
  nlohmann::json doc{{"structure", s}};
  const Config c = Config::from_json(doc);
  ParticipantAir air(CaseAir::parse(c));
  const MsdParameters p = parse_msd_parameters(c.section("structure"), air);
  EXPECT_EQ(p.integrator.method, IntegratorSettings::Method::rk2);
  EXPECT_EQ(p.integrator.max_substep, 2.5e-5);  // the default
  EXPECT_EQ(fixed_step_settings(MsdModel(p)).table, FixedStepSettings::Table::rk2);
  // A case without the key: CVODE.
  nlohmann::json old = c9_section();
  nlohmann::json old_doc{{"structure", old}};
  const Config oc = Config::from_json(old_doc);
  EXPECT_EQ(parse_msd_parameters(oc.section("structure"), air).integrator.method, IntegratorSettings::Method::cvode);

  auto with = [&](const char* method, const char* key, nlohmann::json value) {
    nlohmann::json t = c9_section();
    t["integrator"]["method"] = method;
    t["integrator"][key] = value;
    return error_path(t);
  };
  EXPECT_EQ(with("rk2", "max_order", 3), "structure.integrator.max_order");
  EXPECT_EQ(with("rk3", "linear_solver", "dense"), "structure.integrator.linear_solver");
  EXPECT_EQ(with("cvode", "substeps_per_coupling_step", 4), "structure.integrator.substeps_per_coupling_step");
  EXPECT_EQ(with("cvode", "max_substep_s", 1e-5), "structure.integrator.max_substep_s");
  EXPECT_EQ(with("rk2", "newton_iterations_per_stage", 2), "structure.integrator.newton_iterations_per_stage");
  EXPECT_EQ(with("trbdf2", "newton_iterations_per_stage", 2), "");
  EXPECT_EQ(with("rk2", "max_substep_s", 0.0), "structure.integrator.max_substep_s");
  EXPECT_EQ(with("rk2", "substeps_per_coupling_step", 0), "structure.integrator.substeps_per_coupling_step");
  EXPECT_EQ(with("euler", "max_substep_s", 1e-5), "structure.integrator.method");
  nlohmann::json both = c9_section();
  both["integrator"]["method"] = "rk2";
  both["integrator"]["max_substep_s"] = 1e-5;
  both["integrator"]["substeps_per_coupling_step"] = 4;
  EXPECT_EQ(error_path(both), "structure.integrator.max_substep_s");
}
