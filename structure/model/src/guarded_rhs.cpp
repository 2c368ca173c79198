// GuardedRhs: see guarded_rhs.hpp.
#include "guarded_rhs.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace cosim::structure {

int GuardedRhs::operator()(double t, const double* y, double* f) {
  try {
    system_.rhs(t, y, f);
  } catch (...) {
    failure_ = std::current_exception();
    return -1;  // unrecoverable
  }
  for (int i = 0; i < n_; ++i)
    if (!std::isfinite(f[i])) return 1;  // recoverable: the integrator may retry with a smaller step
  return 0;
}

void GuardedRhs::clear() {
  failure_ = nullptr;
  message_.clear();
}

std::string GuardedRhs::reason() const {
  if (failure_) {
    try {
      std::rethrow_exception(failure_);
    } catch (const std::exception& e) {
      return std::string(": the model raised: ") + e.what();
    } catch (...) {
      return ": the model raised an unknown exception";
    }
  }
  return " " + message_;
}

void GuardedRhs::error_handler(int code, const char* module, const char* function, char* msg, void* user) {
  std::ostringstream o;
  o << "(" << (module ? module : "") << "::" << (function ? function : "") << ", code " << code << ": "
    << (msg ? msg : "") << ")";
  static_cast<GuardedRhs*>(user)->message_ = o.str();
}

std::string take_flag_name(char* name, const char* unknown) {
  std::string s = name ? name : unknown;
  std::free(name);
  return s;
}

}  // namespace cosim::structure
