// The deprecated key spellings, see key_spellings.hpp.
#include "cosim/common/key_spellings.hpp"

#include <map>

namespace cosim {

std::string deprecated_spelling(const std::string& name) {
  // current spelling -> spelling before the "_per_" convention
  static const std::map<std::string, std::string> older = {
      {"density_kg_per_m3", "density_kg_m3"},
      {"kinematic_viscosity_m2_per_s", "kinematic_viscosity_m2_s"},
      {"mass_per_area_kg_per_m2", "mass_per_area_kg_m2"},
      {"max_speed_m_per_s", "max_speed_m_s"},
      {"reference_speed_m_per_s", "reference_speed_m_s"},
      {"initial_velocity_m_per_s", "initial_velocity_m_s"},
      {"tow_velocity_m_per_s", "tow_velocity_m_s"},
      {"descent_velocity_m_per_s", "descent_velocity_m_s"},
      {"velocity_m_per_s", "velocity_m_s"},
      {"gravity_m_per_s2", "gravity_m_s2"},
  };
  auto it = older.find(name);
  return it == older.end() ? std::string() : it->second;
}

}  // namespace cosim
