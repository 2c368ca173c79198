// The "air" section and the participants' deprecated air keys, see air_settings.hpp.
#include "cosim/common/air_settings.hpp"

#include "cosim/common/log.hpp"
#include "cosim/common/standard_atmosphere.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cosim {
namespace {

constexpr const char* kDefaultSource = "default: standard sea level";
constexpr const char* kDensity = "density_kg_per_m3";
constexpr const char* kKinematic = "kinematic_viscosity_m2_per_s";
constexpr const char* kDynamic = "dynamic_viscosity_pa_s";

// Two values given for the same air agree when they are equal to 9 digits: a
// value copied from another key agrees, a different air does not.
bool agree(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

std::string format(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// The standard's sea level with its tabulated density 1.2250 kg/m^3 (the ideal
// gas gives 1.2249992): today's default of every participant, kept exactly.
Air standard_sea_level() { return Air::from_dynamic(1.225, us1976::at_altitude(0.0).dynamic_viscosity); }

}  // namespace

CaseAir CaseAir::parse(const Config& root) {
  CaseAir c;
  c.air = standard_sea_level();
  c.density_source = c.viscosity_source = kDefaultSource;
  if (!root.has("air")) {
    (void)root.optional_section("air");
    return c;
  }
  const Config a = root.section("air");
  c.given = true;
  const bool rho = a.has(kDensity), nu = a.has(kKinematic), mu = a.has(kDynamic);
  if (a.has("altitude_m")) {
    if (rho || nu || mu)
      throw a.error(rho  ? kDensity
                    : nu ? kKinematic
                         : kDynamic,
                    "give either " + a.path_of("altitude_m") +
                        " (the standard atmosphere) or the density and a viscosity, not both");
    const double z = a.real("altitude_m", Bounds::closed(us1976::min_altitude_m, us1976::max_altitude_m));
    c.air = us1976::at_altitude(z);
    c.density_source = c.viscosity_source = a.path_of("altitude_m");
  } else {
    if (!rho)
      throw a.error(kDensity, "missing: give " + a.path_of("altitude_m") + ", or " + a.path_of(kDensity) + " with " +
                                  a.path_of(kKinematic) + " or " + a.path_of(kDynamic));
    if (nu && mu)
      throw a.error(kDynamic, "give one of " + a.path_of(kKinematic) + " and " + a.path_of(kDynamic) + ", not both");
    if (!nu && !mu)
      throw a.error(kKinematic, "missing: give " + a.path_of(kKinematic) + " or " + a.path_of(kDynamic) + " with " +
                                    a.path_of(kDensity));
    const double density = a.real(kDensity, Bounds::positive());
    c.air = nu ? Air::from_kinematic(density, a.real(kKinematic, Bounds::positive()))
               : Air::from_dynamic(density, a.real(kDynamic, Bounds::positive()));
    c.density_source = a.path_of(kDensity);
    c.viscosity_source = a.path_of(nu ? kKinematic : kDynamic);
  }
  a.check_unknown();
  return c;
}

ParticipantAir::ParticipantAir(CaseAir case_air) : case_(std::move(case_air)) {}

namespace {

// A participant's own key for a quantity of the air: read and warned about
// when present; checked against the "air" section when there is one.
std::optional<double> read_deprecated(const Config& section, const std::string& key, Bounds bounds,
                                      const CaseAir& case_air, double case_value, const std::string& case_source,
                                      const char* unit) {
  if (!section.has(key)) {
    (void)section.real_or(key, 0.0, bounds);  // known, for check_unknown's suggestions
    return std::nullopt;
  }
  const double own = section.real(key, bounds);
  log::warn(section.path_of(key) +
            " is deprecated: give the air once, in the case's \"air\" section "
            "(docs/case-file.md)");
  if (case_air.given && !agree(own, case_value))
    throw section.error(key, "disagrees with the \"air\" section: " + format(own) + " " + unit + " here, " +
                                 format(case_value) + " " + unit + " from " + case_source +
                                 "; remove this deprecated key");
  return own;
}

}  // namespace

// A participant that reads a quantity twice (the structure's drag and the
// coupling's added mass, say) must find one value: otherwise it would compute
// with two airs at once.
void ParticipantAir::settle(std::optional<Used>& slot, Used now, const Config& section, const std::string& key,
                            const char* unit) {
  if (slot && !agree(slot->value, now.value))
    throw section.error(key, format(now.value) + " " + unit + " (" + now.from + ") differs from the " +
                                 format(slot->value) + " " + unit + " this participant also reads (" + slot->from +
                                 "); give the air once, in the case's \"air\" section (docs/case-file.md)");
  if (!slot) slot = std::move(now);
}

double ParticipantAir::density(const Config& section, const std::string& deprecated_key, Bounds bounds) {
  auto own = read_deprecated(section, deprecated_key, bounds, case_, case_.air.density, case_.density_source, "kg/m^3");
  settle(
      density_,
      own && !case_.given ? Used{*own, section.path_of(deprecated_key)} : Used{case_.air.density, case_.density_source},
      section, deprecated_key, "kg/m^3");
  return density_->value;
}

double ParticipantAir::kinematic_viscosity(const Config& section, const std::string& deprecated_key,
                                           std::optional<double> default_without_air) {
  auto own = read_deprecated(section, deprecated_key, Bounds::positive(), case_, case_.air.kinematic_viscosity,
                             case_.viscosity_source, "m^2/s");
  Used now{case_.air.kinematic_viscosity, case_.viscosity_source};
  if (own && !case_.given) now = Used{*own, section.path_of(deprecated_key)};
  else if (!case_.given && default_without_air)
    now = Used{*default_without_air, "default of " + section.path_of(deprecated_key)};
  settle(viscosity_, now, section, deprecated_key, "m^2/s");
  return viscosity_->value;
}

Air ParticipantAir::air() const {
  const Air& a = case_.air;
  const double rho = density_ ? density_->value : a.density;
  const double nu = viscosity_ ? viscosity_->value : a.kinematic_viscosity;
  if (rho == a.density && nu == a.kinematic_viscosity) return a;
  return Air::from_kinematic(rho, nu);
}

void ParticipantAir::record(Recorder& recorder) const {
  const Air a = air();
  recorder.create_group("/air");
  recorder.write_attribute("/air", "density_kg_m3", a.density);
  recorder.write_attribute("/air", "dynamic_viscosity_pa_s", a.dynamic_viscosity);
  recorder.write_attribute("/air", "kinematic_viscosity_m2_s", a.kinematic_viscosity);
  auto source = [](const std::optional<Used>& used, const std::string& case_source) {
    return used ? used->from : case_source + " (not read by this participant)";
  };
  recorder.write_attribute("/air", "density_source", source(density_, case_.density_source));
  recorder.write_attribute("/air", "viscosity_source", source(viscosity_, case_.viscosity_source));
  if (a.altitude) recorder.write_attribute("/air", "altitude_m", *a.altitude);
  if (a.temperature) recorder.write_attribute("/air", "temperature_k", *a.temperature);
  if (a.pressure) recorder.write_attribute("/air", "pressure_pa", *a.pressure);
}

nlohmann::json ParticipantAir::report() const {
  nlohmann::json r = nlohmann::json::object();
  if (density_) r[kDensity] = {{"value", density_->value}, {"from", density_->from}};
  if (viscosity_) r[kKinematic] = {{"value", viscosity_->value}, {"from", viscosity_->from}};
  return r;
}

std::optional<std::string> air_disagreement(const nlohmann::json& fluid, const nlohmann::json& structure) {
  std::string out;
  for (const auto& [key, unit] : {std::pair{kDensity, "kg/m^3"}, std::pair{kKinematic, "m^2/s"}}) {
    if (!fluid.is_object() || !structure.is_object() || !fluid.contains(key) || !structure.contains(key)) continue;
    const auto &f = fluid[key], &s = structure[key];
    if (!f.contains("value") || !s.contains("value") || !f["value"].is_number() || !s["value"].is_number()) continue;
    const double fv = f["value"].get<double>(), sv = s["value"].get<double>();
    if (agree(fv, sv)) continue;
    auto from = [](const nlohmann::json& j) { return j.value("from", std::string("unknown")); };
    out += std::string(out.empty() ? "" : "; ") + key + " " + format(fv) + " " + unit + " for the fluid (" + from(f) +
           "), " + format(sv) + " " + unit + " for the structure (" + from(s) + ")";
  }
  if (out.empty()) return std::nullopt;
  return "the participants would see different air: " + out +
         "; give the air once, in the case's \"air\" section (docs/case-file.md)";
}

}  // namespace cosim
