#include "app/cli/commands.h"

namespace fm::cli {

// Defined in the <name>_command.cpp files.
// (none yet)

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {

  };
  return all;
}

}  // namespace fm::cli
