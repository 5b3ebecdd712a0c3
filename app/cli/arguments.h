#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace fm::cli {

// kExitInterrupted: cancelled by SIGINT (128 + SIGINT, as a shell reports it).
enum ExitCode { kExitOk = 0, kExitBadInput = 1, kExitUsage = 2, kExitInterrupted = 130 };

// Thrown for a malformed command line; main() prints it with the command's usage and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::string name;       // "--size"
  std::string valueName;  // "H|auto"; empty for a flag
  std::string help;
  std::string shortName = {};  // "-o"
};

struct CommandSpec {
  std::string name;         // "mesh"
  std::string positionals;  // "IN"
  std::string summary;      // one line
  int minPositionals = 0;
  int maxPositionals = 0;
  std::vector<OptionSpec> options;
  std::string details = {};  // extra text for --help

  std::string usage() const;  // the full --help text
};

// The parsed command line of one subcommand.
class Arguments {
 public:
  Arguments(const CommandSpec& spec, const std::vector<std::string>& args);  // throws UsageError

  bool helpRequested() const { return help_; }
  const std::vector<std::string>& positionals() const { return positionals_; }
  bool has(const std::string& option) const { return values_.count(option) > 0; }
  std::string value(const std::string& option, const std::string& fallback = {}) const;
  // Typed values; a malformed number is a UsageError naming the option.
  double number(const std::string& option, double fallback) const;
  int integer(const std::string& option, int fallback) const;

 private:
  std::vector<std::string> positionals_;
  std::map<std::string, std::string> values_;
  bool help_ = false;
};

}  // namespace fm::cli
