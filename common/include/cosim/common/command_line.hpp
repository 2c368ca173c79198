// The command lines of the project's programs (cosim, the participants, the
// grid and wake tools), parsed with CLI11: each program declares its options
// on a CLI::App, each with its meaning and unit, and parses them here, so that
// every program answers --help and a bad or missing option alike.
#pragma once

#include <CLI/CLI.hpp>

namespace cosim {

// The exit status of bad usage (as of a bad case file).
constexpr int kBadUsage = 2;

// Parses argv into `app`. Returns -1 when the program goes on, else the status
// to exit with: 0 after --help (printed to stdout), kBadUsage after a bad or
// missing option (printed to stderr as "PROGRAM: what is wrong", naming the
// option, and a pointer to --help).
int parse_command_line(CLI::App& app, int argc, char** argv);

// Bad usage found after parsing (a combination of options): the message as
// parse_command_line prints it; returns kBadUsage.
int bad_usage(const CLI::App& app, const std::string& what);

}  // namespace cosim
