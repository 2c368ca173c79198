// The case file's "air" section: the air's density and viscosity, given once
// and read by both participants, and the participants' older keys for the
// same quantities (fluid.density_kg_per_m3, structure.air_density_kg_per_m3, the
// stubs' density_kg_per_m3 ...), kept as deprecated aliases.
//
//   "air": {"altitude_m": 3000}                    the U.S. Standard Atmosphere 1976
//   "air": {"density_kg_per_m3": 1.225, "kinematic_viscosity_m2_per_s": 1.5e-5}
//   "air": {"density_kg_per_m3": 1.225, "dynamic_viscosity_pa_s": 1.8e-5}
//
// Without the section the air is the standard sea level (density 1.225 kg/m^3,
// the standard's sea-level viscosity) unless a participant's own key says
// otherwise. With it, a participant's own key must agree with it (relative
// difference at most 1e-9); a disagreeing key is a case-file error naming its
// path. Keys and units: docs/case-file.md, "air".
#pragma once

#include "cosim/common/air.hpp"
#include "cosim/common/config.hpp"
#include "cosim/common/recorder.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace cosim {

struct CaseAir {
  Air air;             // the section's air, or the standard sea level
  bool given = false;  // the case has an "air" section
  // The section's keys the density and the viscosity come from ("air.altitude_m" ...).
  std::string density_source, viscosity_source;

  // Reads and checks the root's optional "air" section (unknown keys included).
  static CaseAir parse(const Config& root);
};

// The air one participant uses: the case's, with the participant's deprecated
// keys where there is no "air" section. Each quantity the participant reads is
// remembered with the JSON path it came from, for the record (record()) and
// for the launcher, which refuses a case whose participants would see
// different air (report(), disagreement()).
class ParticipantAir {
 public:
  explicit ParticipantAir(CaseAir case_air);

  // The air density [kg/m^3]. `deprecated_key` (in `section`) is the
  // participant's own older key: read when present, with a warning on stderr;
  // without an "air" section its value is used, with one it must agree. Asked
  // twice (two keys of one participant), the answers must agree too.
  double density(const Config& section, const std::string& deprecated_key, Bounds bounds = Bounds::positive());
  // The kinematic viscosity [m^2/s], likewise; `default_without_air` is the
  // participant's own default when neither the section nor its key gives one.
  double kinematic_viscosity(const Config& section, const std::string& deprecated_key,
                             std::optional<double> default_without_air = std::nullopt);

  // The air as this participant uses it (its density and viscosity; the
  // altitude, temperature and pressure when they are the standard atmosphere's).
  Air air() const;
  // Writes air() as attributes of the group /air: density_kg_m3,
  // dynamic_viscosity_pa_s, kinematic_viscosity_m2_s, density_source,
  // viscosity_source, and altitude_m, temperature_k, pressure_pa when from an altitude.
  void record(Recorder& recorder) const;

  // What this participant read: {"density_kg_per_m3": {"value": v, "from": path}, ...}.
  nlohmann::json report() const;
  // The line a participant prints on stdout under --validate for the launcher.
  static constexpr const char* report_prefix = "cosim-air-used: ";

 private:
  struct Used {
    double value = 0.0;
    std::string from;
  };
  static void settle(std::optional<Used>& slot, Used now, const Config& section, const std::string& key,
                     const char* unit);
  CaseAir case_;
  std::optional<Used> density_, viscosity_;
};

// The launcher's check on the two participants' report()s: a message naming
// both paths when a quantity both read differs (relative difference above
// 1e-9); nothing when they agree.
std::optional<std::string> air_disagreement(const nlohmann::json& fluid_report, const nlohmann::json& structure_report);

}  // namespace cosim
