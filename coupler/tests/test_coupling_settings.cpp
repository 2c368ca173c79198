// The "coupling" section (coupling_settings.hpp, docs/coupling.md "Keys"):
// the implicit section is checked with either scheme, so that a case switches
// scheme with one --set; an added-mass stabilisation is an error where it
// would do nothing; errors name the key.
#include "cosim/config.hpp"
#include "cosim/coupling_settings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace cosim;

namespace {

CouplingSettings parse(const std::string& body) {
  return CouplingSettings::parse(
      Config::from_json(nlohmann::json::parse(R"({"coupling": )" + body + "}")).section("coupling"));
}

std::string error_path(const std::string& body) {
  try {
    parse(body);
  } catch (const ConfigError& e) {
    return e.path();
  }
  return "(no error)";
}

}  // namespace

TEST(CouplingSettings, ImplicitSectionIsReadWithTheExplicitSchemeToo) {
  CouplingSettings s = parse(R"({"scheme": "explicit", "implicit": {"acceleration": {"reuse_steps": 16}}})");
  EXPECT_EQ(s.scheme, "explicit");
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

TEST(CouplingSettings, SpinWaitIsBetweenZeroAndOneSecond) {
  EXPECT_DOUBLE_EQ(parse(R"({})").spin_wait, 0.0);
  EXPECT_DOUBLE_EQ(parse(R"({"spin_wait_s": 0.02})").spin_wait, 0.02);
  EXPECT_EQ(error_path(R"({"spin_wait_s": 2})"), "coupling.spin_wait_s");
  EXPECT_EQ(error_path(R"({"spin_wait_s": -0.1})"), "coupling.spin_wait_s");
}
