// The case file's "air" section and the participants' deprecated air keys
// (air_settings.hpp): the forms, the defaults of old cases, and errors that
// name their JSON path.
#include "cosim/common/air_settings.hpp"
#include "cosim/common/recorder.hpp"
#include "cosim/common/standard_atmosphere.hpp"

#include <gtest/gtest.h>

#include <hdf5.h>

#include <string>

using namespace cosim;

namespace {

Config parse(const std::string& text) { return Config::from_json(nlohmann::json::parse(text)); }

std::string error_path(const std::string& text) {
  try {
    CaseAir::parse(parse(text));
  } catch (const ConfigError& e) {
    return e.path();
  }
  return "(no error)";
}

// The path named by the error a participant's deprecated key raises, or "(no error)".
std::string participant_error(const std::string& text, const std::string& key, bool viscosity = false) {
  const Config root = parse(text);
  try {
    ParticipantAir air(CaseAir::parse(root));
    if (viscosity) air.kinematic_viscosity(root.section("fluid"), key, 1.5e-5);
    else
      air.density(root.section("fluid"), key);
  } catch (const ConfigError& e) {
    return e.path();
  }
  return "(no error)";
}

}  // namespace

TEST(AirSection, AltitudeIsTheStandardAtmosphere) {
  const CaseAir c = CaseAir::parse(parse(R"({"air": {"altitude_m": 3000}})"));
  EXPECT_TRUE(c.given);
  const Air expected = us1976::at_altitude(3000);
  EXPECT_EQ(c.air.density, expected.density);
  EXPECT_EQ(c.air.dynamic_viscosity, expected.dynamic_viscosity);
  EXPECT_NEAR(c.air.density, 0.90925, 0.5e-5);  // Table I at 3000 m
  ASSERT_TRUE(c.air.altitude.has_value());
  EXPECT_EQ(*c.air.altitude, 3000.0);
  EXPECT_EQ(c.density_source, "air.altitude_m");
}

TEST(AirSection, DensityWithEitherViscosity) {
  const CaseAir k =
      CaseAir::parse(parse(R"({"air": {"density_kg_per_m3": 1.225, "kinematic_viscosity_m2_per_s": 1.5e-5}})"));
  EXPECT_EQ(k.air.density, 1.225);
  EXPECT_EQ(k.air.kinematic_viscosity, 1.5e-5);
  EXPECT_DOUBLE_EQ(k.air.dynamic_viscosity, 1.225 * 1.5e-5);
  EXPECT_FALSE(k.air.altitude.has_value());
  const CaseAir d = CaseAir::parse(parse(R"({"air": {"density_kg_per_m3": 1.0, "dynamic_viscosity_pa_s": 2e-5}})"));
  EXPECT_EQ(d.air.dynamic_viscosity, 2e-5);
  EXPECT_DOUBLE_EQ(d.air.kinematic_viscosity, 2e-5);
  EXPECT_EQ(d.viscosity_source, "air.dynamic_viscosity_pa_s");
}

TEST(AirSection, WithoutItTheStandardSeaLevel) {
  const CaseAir c = CaseAir::parse(parse(R"({"run": {}})"));
  EXPECT_FALSE(c.given);
  EXPECT_EQ(c.air.density, 1.225);  // the tabulated sea-level density, today's default bit for bit
  EXPECT_NEAR(c.air.dynamic_viscosity, 1.7894e-5, 0.5e-9);
}

TEST(AirSection, ErrorsNameThePath) {
  EXPECT_EQ(error_path(R"({"air": {"altitude_m": 90000}})"), "air.altitude_m");
  EXPECT_EQ(error_path(R"({"air": {"altitude_m": -6000}})"), "air.altitude_m");
  EXPECT_EQ(error_path(R"({"air": {"altitude_m": "high"}})"), "air.altitude_m");
  EXPECT_EQ(error_path(R"({"air": {"altitude_m": 3000, "density_kg_per_m3": 1.0}})"), "air.density_kg_per_m3");
  EXPECT_EQ(error_path(R"({"air": {"altitude_m": 3000, "kinematic_viscosity_m2_per_s": 1e-5}})"),
            "air.kinematic_viscosity_m2_per_s");
  EXPECT_EQ(error_path(R"({"air": {"density_kg_per_m3": 1.0}})"), "air.kinematic_viscosity_m2_per_s");
  EXPECT_EQ(error_path(R"({"air": {"kinematic_viscosity_m2_per_s": 1e-5}})"), "air.density_kg_per_m3");
  EXPECT_EQ(
      error_path(
          R"({"air": {"density_kg_per_m3": 1, "kinematic_viscosity_m2_per_s": 1e-5, "dynamic_viscosity_pa_s": 1e-5}})"),
      "air.dynamic_viscosity_pa_s");
  EXPECT_EQ(error_path(R"({"air": {"density_kg_per_m3": -1, "kinematic_viscosity_m2_per_s": 1e-5}})"),
            "air.density_kg_per_m3");
  EXPECT_EQ(error_path(R"({"air": {"altitude_m": 3000, "temperature_k": 270}})"), "air.temperature_k");
  EXPECT_EQ(error_path(R"({"air": {}})"), "air.density_kg_per_m3");
  EXPECT_EQ(error_path(R"({"air": 3000})"), "air");
}

TEST(ParticipantAir, DeprecatedKeyWithoutAirSectionIsUsed) {
  const Config root = parse(R"({"fluid": {"density_kg_per_m3": 1.0, "kinematic_viscosity_m2_per_s": 0.01}})");
  ParticipantAir air(CaseAir::parse(root));
  EXPECT_EQ(air.density(root.section("fluid"), "density_kg_per_m3"), 1.0);
  EXPECT_EQ(air.kinematic_viscosity(root.section("fluid"), "kinematic_viscosity_m2_per_s", 1.5e-5), 0.01);
  EXPECT_EQ(air.report()["density_kg_per_m3"]["from"], "fluid.density_kg_per_m3");
  EXPECT_EQ(air.air().density, 1.0);
  EXPECT_EQ(air.air().kinematic_viscosity, 0.01);
}

// An old case with none of the keys keeps today's values exactly: 1.225 kg/m^3 and,
// for the fluid, 1.5e-5 m^2/s.
TEST(ParticipantAir, OldDefaultsAreKept) {
  const Config root = parse(R"({"fluid": {}})");
  ParticipantAir air(CaseAir::parse(root));
  EXPECT_EQ(air.density(root.section("fluid"), "density_kg_per_m3"), 1.225);
  EXPECT_EQ(air.kinematic_viscosity(root.section("fluid"), "kinematic_viscosity_m2_per_s", 1.5e-5), 1.5e-5);
}

TEST(ParticipantAir, TheAirSectionWinsAndAgreeingKeysAreAccepted) {
  const Config root = parse(R"({"air": {"density_kg_per_m3": 1.225, "kinematic_viscosity_m2_per_s": 1.5e-5},
                               "fluid": {"density_kg_per_m3": 1.225}})");
  ParticipantAir air(CaseAir::parse(root));
  EXPECT_EQ(air.density(root.section("fluid"), "density_kg_per_m3"), 1.225);
  EXPECT_EQ(air.kinematic_viscosity(root.section("fluid"), "kinematic_viscosity_m2_per_s", 1.5e-5), 1.5e-5);
  EXPECT_EQ(air.report()["density_kg_per_m3"]["from"], "air.density_kg_per_m3");
  // With an altitude, the section's air and not the fluid's own default.
  const Config high = parse(R"({"air": {"altitude_m": 3000}, "fluid": {}})");
  ParticipantAir at_3000(CaseAir::parse(high));
  EXPECT_EQ(at_3000.kinematic_viscosity(high.section("fluid"), "kinematic_viscosity_m2_per_s", 1.5e-5),
            us1976::at_altitude(3000).kinematic_viscosity);
}

TEST(ParticipantAir, DisagreeingKeyIsRefusedNamingItsPath) {
  EXPECT_EQ(
      participant_error(R"({"air": {"altitude_m": 3000}, "fluid": {"density_kg_per_m3": 1.225}})", "density_kg_per_m3"),
      "fluid.density_kg_per_m3");
  EXPECT_EQ(participant_error(R"({"air": {"density_kg_per_m3": 1.225, "kinematic_viscosity_m2_per_s": 1.5e-5},
                                  "fluid": {"kinematic_viscosity_m2_per_s": 1.6e-5}})",
                              "kinematic_viscosity_m2_per_s", true),
            "fluid.kinematic_viscosity_m2_per_s");
  EXPECT_EQ(participant_error(R"({"air": {"altitude_m": 0}, "fluid": {"density_kg_per_m3": 1.2249991558877}})",
                              "density_kg_per_m3"),
            "(no error)");
  EXPECT_EQ(participant_error(R"({"fluid": {"density_kg_per_m3": 0}})", "density_kg_per_m3"),
            "fluid.density_kg_per_m3");
}

// One participant reading the density twice (the structure's drag and the
// coupling's added-mass disk) must find one value.
TEST(ParticipantAir, TwoKeysOfOneParticipantMustAgree) {
  const Config root = parse(R"({"coupling": {"added_mass": {"density_kg_per_m3": 1.0}},
                               "structure": {"air_density_kg_per_m3": 1.225}})");
  ParticipantAir air(CaseAir::parse(root));
  EXPECT_EQ(air.density(root.section("coupling").section("added_mass"), "density_kg_per_m3"), 1.0);
  try {
    air.density(root.section("structure"), "air_density_kg_per_m3");
    ADD_FAILURE() << "two densities in one participant were accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "structure.air_density_kg_per_m3");
    EXPECT_NE(std::string(e.what()).find("coupling.added_mass.density_kg_per_m3"), std::string::npos) << e.what();
  }
  const Config same = parse(R"({"coupling": {"added_mass": {"density_kg_per_m3": 1.225}}, "structure": {}})");
  ParticipantAir agreeing(CaseAir::parse(same));
  agreeing.density(same.section("coupling").section("added_mass"), "density_kg_per_m3");
  EXPECT_EQ(agreeing.density(same.section("structure"), "air_density_kg_per_m3"), 1.225);
}

TEST(ParticipantAir, LauncherCheckNamesBothPaths) {
  const Config root = parse(R"({"fluid": {"density_kg_per_m3": 1.225, "kinematic_viscosity_m2_per_s": 1.5e-5},
                               "structure": {"air_density_kg_per_m3": 1.0}})");
  ParticipantAir fluid(CaseAir::parse(root)), structure(CaseAir::parse(root));
  fluid.density(root.section("fluid"), "density_kg_per_m3");
  fluid.kinematic_viscosity(root.section("fluid"), "kinematic_viscosity_m2_per_s", 1.5e-5);
  structure.density(root.section("structure"), "air_density_kg_per_m3", Bounds::non_negative());
  const auto message = air_disagreement(fluid.report(), structure.report());
  ASSERT_TRUE(message.has_value());
  EXPECT_NE(message->find("fluid.density_kg_per_m3"), std::string::npos) << *message;
  EXPECT_NE(message->find("structure.air_density_kg_per_m3"), std::string::npos) << *message;
  // The viscosity is the fluid's only: not compared.
  EXPECT_EQ(message->find("viscosity"), std::string::npos) << *message;
  // Agreeing sides, and a side that reports nothing, pass.
  const Config same = parse(R"({"fluid": {"density_kg_per_m3": 1.225}, "structure": {}})");
  ParticipantAir f2(CaseAir::parse(same)), s2(CaseAir::parse(same));
  f2.density(same.section("fluid"), "density_kg_per_m3");
  s2.density(same.section("structure"), "air_density_kg_per_m3");
  EXPECT_FALSE(air_disagreement(f2.report(), s2.report()).has_value());
  EXPECT_FALSE(air_disagreement(fluid.report(), nlohmann::json()).has_value());
}

TEST(ParticipantAir, RecordsTheAirUsed) {
  const std::string file = ::testing::TempDir() + "air_record.h5";
  const Config root = parse(R"({"air": {"altitude_m": 3000}, "structure": {}})");
  ParticipantAir air(CaseAir::parse(root));
  air.density(root.section("structure"), "air_density_kg_per_m3");
  {
    Recorder recorder(file, 1);
    air.record(recorder);
  }
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  auto attribute = [&](const char* name) {
    double v = -1;
    hid_t a = H5Aopen_by_name(f, "/air", name, H5P_DEFAULT, H5P_DEFAULT);
    EXPECT_GE(a, 0) << name;
    if (a >= 0) {
      H5Aread(a, H5T_NATIVE_DOUBLE, &v);
      H5Aclose(a);
    }
    return v;
  };
  const Air expected = us1976::at_altitude(3000);
  EXPECT_EQ(attribute("density_kg_m3"), expected.density);
  EXPECT_EQ(attribute("dynamic_viscosity_pa_s"), expected.dynamic_viscosity);
  EXPECT_EQ(attribute("kinematic_viscosity_m2_s"), expected.kinematic_viscosity);
  EXPECT_EQ(attribute("altitude_m"), 3000.0);
  EXPECT_EQ(attribute("temperature_k"), *expected.temperature);
  EXPECT_EQ(attribute("pressure_pa"), *expected.pressure);
  H5Fclose(f);
}
