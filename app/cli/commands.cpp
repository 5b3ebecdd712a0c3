#include "app/cli/commands.h"

namespace fm::cli {

// Defined in the <name>_command.cpp files.
Command improveCommand();

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      improveCommand(),
  };
  return all;
}

}  // namespace fm::cli
