#pragma once

#include <string>
#include <vector>

#include "app/cli/arguments.h"

// The CLI's subcommands. Each lives in its own <name>_command.cpp and returns an exit code.
namespace fm::cli {

struct Command {
  CommandSpec spec;
  int (*run)(const Arguments& args);
};

const std::vector<Command>& commands();

}  // namespace fm::cli
