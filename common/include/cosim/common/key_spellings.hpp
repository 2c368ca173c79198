// The case file's unit-spelling convention, and the older spellings that stay
// accepted as deprecated aliases.
//
// A key names its quantity and then its SI unit: a quotient is written with
// "_per_" and a power with a trailing digit, a product by juxtaposition:
//   initial_velocity_m_per_s, gravity_m_per_s2, density_kg_per_m3,
//   kinematic_viscosity_m2_per_s, fabric_stiffness_n_per_m, dynamic_viscosity_pa_s.
// Keys written before the convention (initial_velocity_m_s, density_kg_m3 ...)
// are still read, with a warning that names the key and its new spelling
// (cosim::Config resolves them; docs/case-file.md lists them).
#pragma once

#include <string>

namespace cosim {

// The deprecated spelling of the key `name` (the last element of a JSON path),
// or an empty string if it has none.
std::string deprecated_spelling(const std::string& name);

}  // namespace cosim
