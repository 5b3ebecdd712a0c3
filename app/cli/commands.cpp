#include "app/cli/commands.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace fm::cli {

// Defined in the <name>_command.cpp files.
Command checkCommand();
Command convertCommand();
Command improveCommand();
Command qualityCommand();
Command meshCommand();
Command refineCommand();
Command repairCommand();
Command simplifyCommand();

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      checkCommand(),    convertCommand(), meshCommand(),   repairCommand(),
      simplifyCommand(), improveCommand(), refineCommand(), qualityCommand(),
  };
  return all;
}

void exitWithoutTeardown(int code) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);
}

}  // namespace fm::cli
