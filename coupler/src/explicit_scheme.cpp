// The explicit (serial staggered) scheme: one exchange a window, nothing to
// repeat, no fields beyond version 1's (PROTOCOL.md §5) — the hooks' defaults
// (coupling_scheme.hpp). Its one part is optional: the added-mass
// stabilisation's load correction (coupling.added_mass,
// added_mass_correction.hpp) on the structure side.
#include "cosim/coupler/added_mass_correction.hpp"
#include "cosim/coupler/coupling_scheme.hpp"

namespace cosim {
namespace {

class ExplicitFluid : public FluidScheme {
 public:
  const char* name() const override { return "explicit"; }
};

class ExplicitStructure : public StructureScheme {
 public:
  using StructureScheme::StructureScheme;
  const char* name() const override { return "explicit"; }
};

}  // namespace

std::unique_ptr<FluidScheme> make_explicit_fluid_scheme() { return std::make_unique<ExplicitFluid>(); }

std::unique_ptr<StructureScheme> make_explicit_structure_scheme(const AddedMassSettings& added_mass, std::size_t n) {
  return std::make_unique<ExplicitStructure>(make_added_mass_correction(added_mass, n));
}

}  // namespace cosim
