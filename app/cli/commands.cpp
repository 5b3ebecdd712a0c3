#include "app/cli/commands.h"

namespace fm::cli {

// Defined in the <name>_command.cpp files.
Command checkCommand();
Command convertCommand();
Command improveCommand();
Command qualityCommand();
Command meshCommand();
Command repairCommand();
Command simplifyCommand();

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      checkCommand(),    convertCommand(), meshCommand(),    repairCommand(),
      simplifyCommand(), improveCommand(), qualityCommand(),
  };
  return all;
}

}  // namespace fm::cli
