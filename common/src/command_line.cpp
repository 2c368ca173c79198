// parse_command_line: see command_line.hpp.
#include "cosim/common/command_line.hpp"

#include <iostream>

namespace cosim {

int bad_usage(const CLI::App& app, const std::string& what) {
  std::cerr << app.get_name() << ": " << what << "\nRun with --help for more information.\n";
  return kBadUsage;
}

int parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return bad_usage(app, e.what());
  }
  return -1;
}

}  // namespace cosim
