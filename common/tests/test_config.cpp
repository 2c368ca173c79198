// Case-file validation: every error names the JSON path of the bad key.
#include "cosim/common/config.hpp"

#include <gtest/gtest.h>

using cosim::Bounds;
using cosim::Config;
using cosim::ConfigError;
using nlohmann::json;

namespace {

std::string error_path(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.path();
  }
  return "<no error>";
}

Config sample() {
  return Config::from_json(json::parse(R"({"fluid": {"cfl": 0.5, "grid": {"cells": 70}, "name": "x"},
                                          "run": {"t_end_s": 1.0, "list": [1, 2, "a"]}})"));
}

}  // namespace

TEST(Config, ReadsTypedValuesAndDefaults) {
  Config c = sample();
  Config fluid = c.section("fluid");
  EXPECT_DOUBLE_EQ(fluid.real("cfl", Bounds::closed(0, 1)), 0.5);
  EXPECT_EQ(fluid.section("grid").integer("cells", 1, 1000), 70);
  EXPECT_DOUBLE_EQ(fluid.real_or("missing_s", 2.5), 2.5);
  EXPECT_EQ(fluid.string_or("scheme", "explicit", {"explicit"}), "explicit");
}

TEST(Config, ErrorsNameTheJsonPath) {
  Config c = sample();
  EXPECT_EQ(error_path([&] { c.section("fluid").real("absent"); }), "fluid.absent");
  EXPECT_EQ(error_path([&] { c.section("fluid").string("cfl"); }), "fluid.cfl");
  EXPECT_EQ(error_path([&] { c.section("fluid").real("cfl", Bounds::closed(0, 0.4)); }), "fluid.cfl");
  EXPECT_EQ(error_path([&] { c.section("fluid").section("grid").integer("cells", 80, 100); }), "fluid.grid.cells");
  EXPECT_EQ(error_path([&] { c.section("run").reals("list"); }), "run.list.2");
  EXPECT_EQ(error_path([&] { c.section("structure"); }), "structure");
  EXPECT_EQ(error_path([&] { c.section("fluid").string("name", {"y", "z"}); }), "fluid.name");
}

TEST(Config, UnknownKeyIsAnErrorWithSuggestion) {
  Config c = Config::from_json(json::parse(R"({"fluid": {"cfll": 0.5}})"));
  Config fluid = c.section("fluid");
  fluid.real_or("cfl", 0.5);
  try {
    fluid.check_unknown();
    FAIL() << "unknown key passed";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "fluid.cfll");
    EXPECT_NE(std::string(e.what()).find("did you mean 'fluid.cfl'"), std::string::npos) << e.what();
  }
}

TEST(Config, KnownKeysPass) {
  Config c = sample();
  Config fluid = c.section("fluid");
  fluid.real("cfl");
  fluid.section("grid").integer("cells");
  fluid.string("name");
  EXPECT_NO_THROW(fluid.check_unknown());
  EXPECT_THROW(c.check_unknown(), ConfigError);  // run.* was never read
}

TEST(Config, OverridesSetValuesByPath) {
  json doc = json::parse(R"({"fluid": {"cfl": 0.5}, "a": [1, 2]})");
  cosim::apply_override(doc, "fluid.cfl=0.4");
  cosim::apply_override(doc, "fluid.scheme=upwind");
  cosim::apply_override(doc, "new.section.value=3");
  cosim::apply_override(doc, "a.1=7");
  EXPECT_DOUBLE_EQ(doc["fluid"]["cfl"].get<double>(), 0.4);
  EXPECT_EQ(doc["fluid"]["scheme"].get<std::string>(), "upwind");
  EXPECT_EQ(doc["new"]["section"]["value"].get<int>(), 3);
  EXPECT_EQ(doc["a"][1].get<int>(), 7);
  EXPECT_THROW(cosim::apply_override(doc, "noequals"), ConfigError);
  EXPECT_THROW(cosim::apply_override(doc, "a.5=1"), ConfigError);
  EXPECT_THROW(cosim::apply_override(doc, "fluid.cfl.x=1"), ConfigError);
}

TEST(Config, NonFiniteAndWrongTypeRejected) {
  Config c = Config::from_json(json::parse(R"({"x": "1.0", "n": 1.5, "b": 1})"));
  EXPECT_THROW(c.real("x"), ConfigError);
  EXPECT_THROW(c.integer("n"), ConfigError);
  EXPECT_THROW(c.boolean("b"), ConfigError);
}

// Unit spellings (key_spellings.hpp): the deprecated spelling is read, its
// errors name the key as written, it counts as known, and both spellings at
// once are refused.
TEST(Config, DeprecatedUnitSpellingIsReadUnderItsCurrentName) {
  Config old = Config::from_json(json::parse(R"({"structure": {"initial_velocity_m_s": -12.5}})"));
  Config s = old.section("structure");
  EXPECT_TRUE(s.has("initial_velocity_m_per_s"));
  EXPECT_EQ(s.real("initial_velocity_m_per_s"), -12.5);
  EXPECT_EQ(s.path_of("initial_velocity_m_per_s"), "structure.initial_velocity_m_s");
  EXPECT_NO_THROW(old.check_unknown());

  Config wrong = Config::from_json(json::parse(R"({"structure": {"initial_velocity_m_s": "fast"}})"));
  EXPECT_EQ(error_path([&] { wrong.section("structure").real("initial_velocity_m_per_s"); }),
            "structure.initial_velocity_m_s");

  Config both =
      Config::from_json(json::parse(R"({"structure": {"initial_velocity_m_s": -1, "initial_velocity_m_per_s": -2}})"));
  EXPECT_EQ(error_path([&] { both.section("structure").real("initial_velocity_m_per_s"); }),
            "structure.initial_velocity_m_s");

  Config current = Config::from_json(json::parse(R"({"air": {"density_kg_per_m3": 1.0}})"));
  EXPECT_EQ(current.section("air").real_or("density_kg_per_m3", 2.0), 1.0);
  EXPECT_EQ(current.section("air").real_or("kinematic_viscosity_m2_per_s", 3.0), 3.0);
}
