#include "cosim/coupler/coupling_scheme.hpp"

namespace cosim {

void StructureScheme::repeat(Participant& link, StructureAdapter&, const proto::Message& loads, const TimeWindow& w) {
  link.fail(proto::ErrorCode::UnexpectedType,
            describe(loads) + " repeats step " + std::to_string(w.step) + " of the " + name() + " scheme");
}

std::unique_ptr<FluidScheme> make_fluid_scheme(const CouplingSettings& c) {
  return c.scheme == SchemeKind::Implicit ? make_implicit_fluid_scheme(c.implicit) : make_explicit_fluid_scheme();
}

std::unique_ptr<StructureScheme> make_structure_scheme(const CouplingSettings& c, std::size_t n) {
  return c.scheme == SchemeKind::Implicit ? make_implicit_structure_scheme(c.implicit)
                                          : make_explicit_structure_scheme(c.added_mass, n);
}

}  // namespace cosim
