// frontmesh-cli: the batch front-end of the FrontMesh core.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/commands.h"

namespace {

void printOverview(std::ostream& out) {
  out << "usage: frontmesh-cli COMMAND [ARGS] [--help]\n\ncommands:\n";
  for (const fm::cli::Command& c : fm::cli::commands()) {
    std::string name = "  " + c.spec.name;
    out << name << std::string(name.size() < 12 ? 12 - name.size() : 1, ' ') << c.spec.summary
        << "\n";
  }
  out << "\nexit codes: 0 ok, 1 invalid input or failed meshing, 2 usage error\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fm::cli;
  if (argc < 2) {
    printOverview(std::cerr);
    return kExitUsage;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    printOverview(std::cout);
    return kExitOk;
  }
  for (const Command& command : commands()) {
    if (command.spec.name != name) continue;
    try {
      Arguments args(command.spec, std::vector<std::string>(argv + 2, argv + argc));
      if (args.helpRequested()) {
        std::cout << command.spec.usage();
        return kExitOk;
      }
      return command.run(args);
    } catch (const UsageError& e) {
      std::cerr << "frontmesh-cli " << name << ": " << e.what() << "\n\n" << command.spec.usage();
      return kExitUsage;
    } catch (const std::exception& e) {
      std::cerr << "frontmesh-cli " << name << ": " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  std::cerr << "frontmesh-cli: unknown command '" << name << "'\n\n";
  printOverview(std::cerr);
  return kExitUsage;
}
