// Minimal logging to stderr: "[role] level: message". The launcher keeps each
// participant's stderr in RUN/<role>.log and shows its last lines on failure.
#pragma once

#include <string>

namespace cosim::log {

void set_prefix(const std::string& prefix);
void info(const std::string& message);
void warn(const std::string& message);
void error(const std::string& message);

}  // namespace cosim::log
