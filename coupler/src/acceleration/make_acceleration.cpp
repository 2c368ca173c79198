#include "acceleration_methods.hpp"

#include <stdexcept>

namespace cosim {

const char* to_string(AccelerationType type) {
  switch (type) {
    case AccelerationType::Constant:
      return "constant";
    case AccelerationType::Aitken:
      return "aitken";
    case AccelerationType::IqnIls:
      return "iqn-ils";
  }
  throw std::invalid_argument("unknown acceleration type");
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
