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

// Ends the process now with `code`, after flushing stdout and stderr. For a command whose output
// files are all written: freeing a large run's meshes page by page would only cost time (about
// a quarter of a second per million triangles).
[[noreturn]] void exitWithoutTeardown(int code);

}  // namespace fm::cli
