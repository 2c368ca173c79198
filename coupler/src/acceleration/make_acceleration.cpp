#include "../spellings.hpp"
#include "acceleration_methods.hpp"

#include <array>
#include <stdexcept>

namespace cosim {

const char* to_string(AccelerationType type) {
  constexpr std::array<Spelling<AccelerationType>, 3> kTypes{{{"constant", AccelerationType::Constant},
                                                              {"aitken", AccelerationType::Aitken},
                                                              {"iqn-ils", AccelerationType::IqnIls}}};
  return spelling_of(kTypes, type, "?");
}

std::unique_ptr<Acceleration> make_acceleration(const AccelerationSettings& s) {
  switch (s.type) {
    case AccelerationType::Constant:
      return std::make_unique<ConstantRelaxation>(s.relaxation);
    case AccelerationType::Aitken:
      return std::make_unique<Aitken>(s.relaxation);
    case AccelerationType::IqnIls:
      return std::make_unique<IqnIls>(s.relaxation, s.reuse_steps, s.filter_epsilon);
  }
  throw std::invalid_argument("unknown acceleration type");
}

}  // namespace cosim
