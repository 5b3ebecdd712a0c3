#include "app/cli/commands.h"

namespace fm::cli {

// Defined in the <name>_command.cpp files.
Command checkCommand();
Command improveCommand();

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      checkCommand(),
      improveCommand(),
  };
  return all;
}

}  // namespace fm::cli
