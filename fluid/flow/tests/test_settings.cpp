// The "fluid" section's predictor keys (fluid_settings.hpp, docs/fluid.md):
// defaults, the CFL bound of each predictor, and errors that name the key.
#include "cosim/common/config.hpp"
#include "cosim/flow/fluid_settings.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace cosim;

namespace {

const char* kGrid = R"("grid": {"cells_around": 40, "cells_out": 30})";

flow::FluidSettings parse(const std::string& keys) {
  const std::string text = std::string(R"({"fluid": {)") + keys + (keys.empty() ? "" : ", ") + kGrid + "}}";
  const Config root = Config::from_json(nlohmann::json::parse(text));
  ParticipantAir air(CaseAir::parse(root));
  return flow::parse_fluid_settings(root.section("fluid"), air);
}

std::string error_path(const std::string& keys) {
  try {
    parse(keys);
  } catch (const ConfigError& e) {
    return e.path();
  }
  return "(no error)";
}

}  // namespace

TEST(FluidSettings, HeunIsTheDefaultPredictor) {
  flow::FluidSettings s = parse("");
  EXPECT_EQ(s.flow.predictor, flow::Predictor::Heun);
  EXPECT_DOUBLE_EQ(s.cfl, 0.5);
}

TEST(FluidSettings, ImplicitPredictorTakesLargeCflNumbers) {
  flow::FluidSettings s = parse(R"("predictor": "implicit", "cfl": 10, "implicit": {"tolerance": 1e-3})");
  EXPECT_EQ(s.flow.predictor, flow::Predictor::Implicit);
  EXPECT_DOUBLE_EQ(s.cfl, 10.0);
  EXPECT_DOUBLE_EQ(s.flow.implicit_tolerance, 1e-3);
  EXPECT_EQ(s.flow.implicit_max_sweeps, 200);
}

TEST(FluidSettings, ErrorsNameTheKey) {
  EXPECT_EQ(error_path(R"("cfl": 10)"), "fluid.cfl");  // beyond Heun's bound of 2
  EXPECT_EQ(error_path(R"("predictor": "implicit", "cfl": 60)"), "fluid.cfl");
  EXPECT_EQ(error_path(R"("predictor": "explicit")"), "fluid.predictor");
  EXPECT_EQ(error_path(R"("predictor": "implicit", "implicit": {"tolerance": 2})"), "fluid.implicit.tolerance");
  EXPECT_EQ(error_path(R"("predictor": "implicit", "implicit": {"max_sweeps": 1})"), "fluid.implicit.max_sweeps");
}

// The time scheme: Euler by default (the records of today's cases), BDF2 with
// the implicit predictor only; the non-orthogonal pressure term off by default.
TEST(FluidSettings, Bdf2TimeSchemeNeedsTheImplicitPredictor) {
  flow::FluidSettings e = parse(R"("predictor": "implicit")");
  EXPECT_EQ(e.flow.time_scheme, flow::TimeScheme::Euler);
  EXPECT_FALSE(e.flow.nonorthogonal_pressure);
  flow::FluidSettings s = parse(
      R"("predictor": "implicit", "time_scheme": "bdf2", "implicit": {"max_corrections": 3}, "pressure": {"nonorthogonal_correction": true})");
  EXPECT_EQ(s.flow.time_scheme, flow::TimeScheme::Bdf2);
  EXPECT_EQ(s.flow.implicit_max_corrections, 3);
  EXPECT_TRUE(s.flow.nonorthogonal_pressure);
  EXPECT_EQ(error_path(R"("time_scheme": "bdf2")"), "fluid.time_scheme");
  EXPECT_EQ(error_path(R"("predictor": "implicit", "time_scheme": "crank_nicolson")"), "fluid.time_scheme");
  EXPECT_EQ(error_path(R"("predictor": "implicit", "implicit": {"max_corrections": 0})"),
            "fluid.implicit.max_corrections");
  EXPECT_EQ(error_path(R"("pressure": {"nonorthogonal_correction": 1})"), "fluid.pressure.nonorthogonal_correction");
}

// The implicit section is read with either predictor, so that a case file
// written for one switches with a single --set fluid.predictor=...
TEST(FluidSettings, ImplicitSectionIsCheckedWithHeunToo) {
  EXPECT_EQ(parse(R"("predictor": "heun", "implicit": {"tolerance": 1e-3})").flow.predictor, flow::Predictor::Heun);
  EXPECT_EQ(error_path(R"("predictor": "heun", "implicit": {"tolerance": -1})"), "fluid.implicit.tolerance");
}

// The fluid's density and viscosity are the case's air (docs/case-file.md, "air"):
// an old case without it keeps 1.225 kg/m^3 and 1.5e-5 m^2/s exactly; with
// {"altitude_m": 3000}, the standard atmosphere's 0.90925 kg/m^3 and
// 1.8628e-5 m^2/s (Table I: mu 1.6938e-5 Pa s / rho); a disagreeing fluid key names its path.
TEST(FluidSettings, DensityAndViscosityAreTheCaseAir) {
  flow::FluidSettings old = parse("");
  EXPECT_EQ(old.flow.density, 1.225);
  EXPECT_EQ(old.flow.kinematic_viscosity, 1.5e-5);
  const std::string fluid = std::string(R"("fluid": {)") + kGrid + "}";
  const Config root = Config::from_json(nlohmann::json::parse(R"({"air": {"altitude_m": 3000}, )" + fluid + "}"));
  ParticipantAir air(CaseAir::parse(root));
  flow::FluidSettings s = flow::parse_fluid_settings(root.section("fluid"), air);
  EXPECT_NEAR(s.flow.density, 0.90925, 0.5e-5);
  EXPECT_NEAR(s.flow.kinematic_viscosity, 1.6938e-5 / 0.90925, 1e-9);
  const Config bad = Config::from_json(nlohmann::json::parse(
      std::string(R"({"air": {"altitude_m": 3000}, "fluid": {"kinematic_viscosity_m2_per_s": 1.5e-5, )") + kGrid +
      "}}"));
  ParticipantAir bad_air(CaseAir::parse(bad));
  try {
    flow::parse_fluid_settings(bad.section("fluid"), bad_air);
    ADD_FAILURE() << "a viscosity disagreeing with the air section was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "fluid.kinematic_viscosity_m2_per_s");
  }
}

// "porosity" (docs/fluid.md, "Porous canopy"): the rated permeability gives
// the law's coefficients; bad or contradictory keys name their path.
TEST(FluidSettings, PorosityFromTheRating) {
  EXPECT_FALSE(parse("").porosity.porous());
  EXPECT_FALSE(parse(R"("porosity": {"rated_flow_m_per_s": 0})").porosity.porous());
  flow::FluidSettings lin = parse(R"("porosity": {"law": "linear", "rated_flow_m_per_s": 0.508})");
  EXPECT_NEAR(lin.porosity.linear, 124.54 / 0.508, 1e-12);
  EXPECT_EQ(lin.porosity.quadratic, 0.0);
  flow::FluidSettings quad = parse(
      R"("porosity": {"law": "quadratic", "rated_flow_m_per_s": 0.5, "rated_pressure_difference_pa": 100, "quadratic_fraction": 0.25})");
  EXPECT_NEAR(quad.porosity.linear, 150.0, 1e-12);
  EXPECT_NEAR(quad.porosity.quadratic, 100.0, 1e-12);
}

TEST(FluidSettings, PorosityErrorsNameTheKey) {
  EXPECT_EQ(error_path(R"("porosity": {"law": "darcy", "rated_flow_m_per_s": 0.5})"), "fluid.porosity.law");
  EXPECT_EQ(error_path(R"("porosity": {"law": "linear"})"), "fluid.porosity.rated_flow_m_per_s");
  EXPECT_EQ(error_path(R"("porosity": {"rated_flow_m_per_s": -0.1})"), "fluid.porosity.rated_flow_m_per_s");
  EXPECT_EQ(error_path(R"("porosity": {"rated_flow_m_per_s": 0.5, "rated_pressure_difference_pa": 0})"),
            "fluid.porosity.rated_pressure_difference_pa");
  EXPECT_EQ(error_path(R"("porosity": {"law": "quadratic", "rated_flow_m_per_s": 0.5})"),
            "fluid.porosity.quadratic_fraction");
  EXPECT_EQ(error_path(R"("porosity": {"law": "quadratic", "rated_flow_m_per_s": 0.5, "quadratic_fraction": 1})"),
            "fluid.porosity.quadratic_fraction");
  EXPECT_EQ(error_path(R"("porosity": {"law": "linear", "rated_flow_m_per_s": 0.5, "quadratic_fraction": 0.5})"),
            "fluid.porosity.quadratic_fraction");
}

TEST(FluidSettings, PorosityNeedsAThinShell) {
  const std::string text =
      R"({"fluid": {"porosity": {"rated_flow_m_per_s": 0.5}, "grid": {"body": "solid", "cells_around": 40, "cells_out": 30}}})";
  try {
    const Config root = Config::from_json(nlohmann::json::parse(text));
    ParticipantAir air(CaseAir::parse(root));
    flow::parse_fluid_settings(root.section("fluid"), air);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "fluid.porosity");
  }
}

// fluid.snapshot_every_s: evenly spaced snapshots over the run, merged with
// snapshot_times_s (a time on both lists written once).
TEST(FluidSettings, SnapshotEveryGivesEvenlySpacedTimesMergedWithTheList) {
  flow::FluidSettings s = parse(R"("snapshot_times_s": [0.05, 0.2], "snapshot_every_s": 0.1)");
  ASSERT_TRUE(s.snapshot_every_s.has_value());
  const std::vector<double> t = flow::snapshot_schedule(s, 0.0, 0.3);
  ASSERT_EQ(t.size(), 5u);  // 0, 0.05, 0.1, 0.2 (once), 0.3
  EXPECT_DOUBLE_EQ(t[0], 0.0);
  EXPECT_DOUBLE_EQ(t[1], 0.05);
  EXPECT_DOUBLE_EQ(t[2], 0.1);
  EXPECT_NEAR(t[3], 0.2, 1e-15);
  EXPECT_NEAR(t[4], 0.3, 1e-15);
  const std::vector<double> later = flow::snapshot_schedule(s, 0.15, 0.3);  // a run starting at 0.15 s
  EXPECT_NEAR(later.front(), 0.05, 1e-15);                             // the list is kept; the adapter skips past times
  EXPECT_EQ(later.size(), 3u);                                         // 0.05, 0.2 (on both lists), 0.3
  EXPECT_EQ(flow::snapshot_schedule(parse(""), 0.0, 3.0).size(), 6u);  // default list only
  EXPECT_EQ(error_path(R"("snapshot_every_s": 0)"), "fluid.snapshot_every_s");
  EXPECT_EQ(error_path(R"("snapshot_every_s": -1)"), "fluid.snapshot_every_s");
}

// "threads": 1 by default (the serial solver bit for bit), 0 = all available
// cores, a count otherwise; a negative or fractional count names the key.
TEST(FluidSettings, ThreadsDefaultToOneAndNameTheKey) {
  EXPECT_EQ(parse("").threads, 1);
  EXPECT_EQ(parse(R"("threads": 0)").threads, 0);
  EXPECT_EQ(parse(R"("threads": 2)").threads, 2);
  EXPECT_EQ(error_path(R"("threads": -1)"), "fluid.threads");
  EXPECT_EQ(error_path(R"("threads": 1.5)"), "fluid.threads");
  EXPECT_EQ(error_path(R"("threads": "all")"), "fluid.threads");
}
