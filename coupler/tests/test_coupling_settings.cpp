// The "coupling" section (coupling_settings.hpp, docs/coupling.md "Keys"):
// the implicit section is checked with either scheme, so that a case switches
// scheme with one --set; an added-mass stabilisation is an error where it
// would do nothing; errors name the key.
#include "cosim/common/config.hpp"
#include "cosim/coupler/coupling_settings.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace cosim;

namespace {

CouplingSettings parse(const std::string& body) {
  const Config root = Config::from_json(nlohmann::json::parse(R"({"coupling": )" + body + "}"));
  ParticipantAir air(CaseAir::parse(root));
  return CouplingSettings::parse(root.section("coupling"), air);
}

std::string error_path(const std::string& body) { return test_support::config_error_path(parse, body); }

}  // namespace

TEST(CouplingSettings, ImplicitSectionIsReadWithTheExplicitSchemeToo) {
  CouplingSettings s = parse(R"({"scheme": "explicit", "implicit": {"acceleration": {"reuse_steps": 16}}})");
  EXPECT_EQ(s.scheme, cosim::SchemeKind::Explicit);
  EXPECT_EQ(s.implicit.acceleration.reuse_steps, 16);
  EXPECT_EQ(error_path(R"({"scheme": "explicit", "implicit": {"acceleration": {"reuse_steps": -1}}})"),
            "coupling.implicit.acceleration.reuse_steps");
}

TEST(CouplingSettings, AddedMassWithTheImplicitSchemeIsAnError) {
  EXPECT_EQ(error_path(R"({"scheme": "implicit", "added_mass": {"disk_radius_m": 1.5}})"), "coupling.added_mass");
  CouplingSettings s = parse(R"({"scheme": "explicit", "added_mass": {"disk_radius_m": 1.5}})");
  EXPECT_TRUE(s.added_mass.enabled);
  EXPECT_NEAR(s.added_mass.mass_per_area, 8 * 1.225 * 1.5 / (3 * M_PI), 1e-12);
}

// The added-mass disk takes the case's air: 8 rho a / (3 pi) with the standard
// atmosphere's rho at 3000 m (0.90925 kg/m^3, Table I); its own density_kg_per_m3
// is a deprecated alias that must agree with the "air" section.
TEST(CouplingSettings, AddedMassDiskTakesTheCaseAir) {
  const Config root = Config::from_json(
      nlohmann::json::parse(R"({"air": {"altitude_m": 3000}, "coupling": {"added_mass": {"disk_radius_m": 1.5}}})"));
  ParticipantAir air(CaseAir::parse(root));
  const CouplingSettings s = CouplingSettings::parse(root.section("coupling"), air);
  EXPECT_NEAR(s.added_mass.mass_per_area, 8 * 0.90925 * 1.5 / (3 * M_PI), 8 * 0.5e-5 * 1.5 / (3 * M_PI));
  const Config bad = Config::from_json(nlohmann::json::parse(
      R"({"air": {"altitude_m": 3000}, "coupling": {"added_mass": {"disk_radius_m": 1.5, "density_kg_per_m3": 1.225}}})"));
  ParticipantAir bad_air(CaseAir::parse(bad));
  try {
    CouplingSettings::parse(bad.section("coupling"), bad_air);
    ADD_FAILURE() << "a density disagreeing with the air section was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "coupling.added_mass.density_kg_per_m3");
  }
}

TEST(CouplingSettings, SpinWaitIsBetweenZeroAndOneSecond) {
  EXPECT_DOUBLE_EQ(parse(R"({})").spin_wait_fluid, 0.0);
  EXPECT_DOUBLE_EQ(parse(R"({})").spin_wait_structure, 0.0);
  EXPECT_DOUBLE_EQ(parse(R"({"spin_wait_s": 0.02})").spin_wait_fluid, 0.02);
  EXPECT_DOUBLE_EQ(parse(R"({"spin_wait_s": 0.02})").spin_wait_structure, 0.02);
  EXPECT_EQ(error_path(R"({"spin_wait_s": 2})"), "coupling.spin_wait_s");
  EXPECT_EQ(error_path(R"({"spin_wait_s": -0.1})"), "coupling.spin_wait_s");
}

TEST(CouplingSettings, LoadInterpolationIsConstantOrLinear) {
  EXPECT_FALSE(parse(R"({"scheme": "implicit"})").implicit.linear_loads);
  EXPECT_FALSE(parse(R"({"implicit": {"load_interpolation": "constant"}})").implicit.linear_loads);
  EXPECT_TRUE(parse(R"({"implicit": {"load_interpolation": "linear"}})").implicit.linear_loads);
  EXPECT_EQ(error_path(R"({"implicit": {"load_interpolation": "quadratic"}})"), "coupling.implicit.load_interpolation");
  EXPECT_EQ(error_path(R"({"implicit": {"load_interpolation": 1}})"), "coupling.implicit.load_interpolation");
}

TEST(CouplingSettings, LoadBlendWeightIsHalfToOneAndOnlyWithBlend) {
  EXPECT_EQ(parse(R"({"implicit": {"load_interpolation": "constant"}})").implicit.end_load_weight, 1.0);
  EXPECT_EQ(parse(R"({"implicit": {"load_interpolation": "blend"}})").implicit.end_load_weight, 0.5);
  EXPECT_EQ(parse(R"({"implicit": {"load_interpolation": "blend", "load_blend_weight": 0.6}})").implicit.end_load_weight,
            0.6);
  EXPECT_FALSE(parse(R"({"implicit": {"load_interpolation": "blend"}})").implicit.linear_loads);
  EXPECT_EQ(error_path(R"({"implicit": {"load_interpolation": "blend", "load_blend_weight": 0.4}})"),
            "coupling.implicit.load_blend_weight");
  EXPECT_EQ(error_path(R"({"implicit": {"load_interpolation": "blend", "load_blend_weight": 1.1}})"),
            "coupling.implicit.load_blend_weight");
  EXPECT_EQ(error_path(R"({"implicit": {"load_blend_weight": 0.6}})"), "coupling.implicit.load_blend_weight");
}

TEST(CouplingSettings, SpinWaitPerSide) {
  const CouplingSettings s = parse(R"({"spin_wait_s": {"fluid": 0.02}})");
  EXPECT_DOUBLE_EQ(s.spin_wait_fluid, 0.02);
  EXPECT_DOUBLE_EQ(s.spin_wait_structure, 0.0);  // a side left out does not poll
  EXPECT_DOUBLE_EQ(parse(R"({"spin_wait_s": {"structure": 0.5}})").spin_wait_structure, 0.5);
  EXPECT_EQ(error_path(R"({"spin_wait_s": {"fluid": 1.5}})"), "coupling.spin_wait_s.fluid");
  EXPECT_EQ(error_path(R"({"spin_wait_s": {"structure": "long"}})"), "coupling.spin_wait_s.structure");
}

TEST(CouplingSettings, ChoicesAreParsedIntoTheirValues) {
  const CouplingSettings defaults = parse("{}");
  EXPECT_EQ(defaults.scheme, SchemeKind::Explicit);
  EXPECT_EQ(defaults.transport, Transport::Ipc);
  EXPECT_EQ(defaults.implicit.acceleration.type, AccelerationType::IqnIls);
  EXPECT_TRUE(defaults.implicit.stop_at_max);
  EXPECT_FALSE(defaults.implicit.extrapolate_from_accepted);
  const CouplingSettings s = parse(R"({"scheme": "implicit", "transport": "tcp", "curve": false,
      "implicit": {"acceleration": {"type": "aitken"}, "on_max_iterations": "warn",
                   "extrapolation_base": "accepted_loads"}})");
  EXPECT_EQ(s.scheme, SchemeKind::Implicit);
  EXPECT_EQ(s.transport, Transport::Tcp);
  EXPECT_EQ(s.implicit.acceleration.type, AccelerationType::Aitken);
  EXPECT_FALSE(s.implicit.stop_at_max);
  EXPECT_TRUE(s.implicit.extrapolate_from_accepted);
  EXPECT_EQ(parse(R"({"implicit": {"acceleration": {"type": "constant"}}})").implicit.acceleration.type,
            AccelerationType::Constant);
  // The spellings back, as the handshake and the status report carry them.
  EXPECT_STREQ(to_string(SchemeKind::Implicit), "implicit");
  EXPECT_STREQ(to_string(Transport::Tcp), "tcp");
  EXPECT_STREQ(to_string(AccelerationType::IqnIls), "iqn-ils");
  EXPECT_EQ(scheme_kind_of("explicit"), SchemeKind::Explicit);
  EXPECT_EQ(scheme_kind_of("Implicit"), std::nullopt);
}

TEST(CouplingSettings, AWrongChoiceNamesTheKeyAndTheAcceptedValues) {
  try {
    parse(R"({"implicit": {"acceleration": {"type": "broyden"}}})");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("coupling.implicit.acceleration.type"), std::string::npos) << what;
    for (const char* accepted : {"constant", "aitken", "iqn-ils"})
      EXPECT_NE(what.find(accepted), std::string::npos) << what;
  }
  EXPECT_EQ(error_path(R"({"scheme": "semi-implicit"})"), "coupling.scheme");
  EXPECT_EQ(error_path(R"({"transport": "udp"})"), "coupling.transport");
  EXPECT_EQ(error_path(R"({"implicit": {"on_max_iterations": "ignore"}})"), "coupling.implicit.on_max_iterations");
  EXPECT_EQ(error_path(R"({"implicit": {"extrapolation_base": "loads"}})"), "coupling.implicit.extrapolation_base");
}

TEST(CouplingSettings, AutoEndpointIsNone) {
  EXPECT_EQ(parse("{}").endpoint, std::nullopt);
  EXPECT_EQ(parse(R"({"endpoint": "auto"})").endpoint, std::nullopt);
  EXPECT_EQ(parse(R"({"endpoint": "ipc:///tmp/cosim-test"})").endpoint, "ipc:///tmp/cosim-test");
  EXPECT_EQ(error_path(R"({"endpoint": "tcp://127.0.0.1:5555"})"), "coupling.endpoint");
}
