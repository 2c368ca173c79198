#include "cosim/common/log.hpp"

#include <cstdio>

namespace cosim::log {
namespace {
std::string g_prefix = "cosim";

void emit(const char* level, const std::string& message) {
  std::fprintf(stderr, "[%s] %s%s\n", g_prefix.c_str(), level, message.c_str());
  std::fflush(stderr);
}
}  // namespace

void set_prefix(const std::string& prefix) { g_prefix = prefix; }
void info(const std::string& message) { emit("", message); }
void warn(const std::string& message) { emit("warning: ", message); }
void error(const std::string& message) { emit("error: ", message); }

}  // namespace cosim::log
