// frontmesh-cli repair: fixes the defects validate refuses (coincident vertices, zero-length and
// repeated segments, crossings, overlaps, spikes, small gaps) and writes the repaired domain.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/read_options.h"
#include "core/domain/repair.h"
#include "core/domain/validate.h"
#include "core/io/file_io.h"

namespace fm::cli {

namespace {

int runRepair(const Arguments& args) {
  const std::string input = args.positionals().at(0);
  const std::string output = args.value("--output");
  if (output.empty()) throw UsageError("'repair' needs an output file: -o OUT");
  const double tolerance = args.number("--tolerance", 0.0);
  if (!(tolerance >= 0) || !std::isfinite(tolerance))
    throw UsageError("option --tolerance expects a distance of at least 0");

  Project project = readFile(input, readOptions(args));
  const int base = project.domain.idBase;
  const RepairResult result = repairDomain(project.domain, tolerance);
  if (args.has("--json")) {
    nlohmann::ordered_json changes = nlohmann::ordered_json::array();
    for (const RepairChange& c : result.changes) {
      std::vector<int> vertices, segments;
      for (int v : c.vertices) vertices.push_back(v + base);
      for (int s : c.segments) segments.push_back(s + base);
      changes.push_back({{"kind", repairKindName(c.kind)},
                         {"message", c.message(base)},
                         {"vertices", vertices},
                         {"segments", segments},
                         {"point", {c.point.x(), c.point.y()}}});
    }
    nlohmann::ordered_json remaining = nlohmann::ordered_json::array();
    for (const DomainIssue& i : result.remaining)
      remaining.push_back({{"kind", issueKindName(i.kind)},
                           {"severity", severityName(i.severity)},
                           {"message", i.message(base)}});
    std::cout << nlohmann::ordered_json{{"file", input},
                                        {"output", output},
                                        {"changes", changes},
                                        {"valid", !hasErrors(result.remaining)},
                                        {"remaining", remaining}}
                     .dump(2)
              << "\n";
  } else {
    // Ids in the changes are the input file's; the output is numbered afresh.
    for (const RepairChange& c : result.changes)
      std::cout << input << ": " << c.message(base) << "\n";
    for (const DomainIssue& i : result.remaining)
      std::cout << output << ": " << severityName(i.severity) << ": " << i.message(base) << "\n";
  }
  project.domain = result.domain;
  project.mesh.reset();  // a mesh of the old boundary does not fit the new one
  writeFile(output, project);
  const size_t errors =
      static_cast<size_t>(std::count_if(result.remaining.begin(), result.remaining.end(),
                                        [](const DomainIssue& i) { return i.isError(); }));
  if (!args.has("--json"))
    std::cerr << "frontmesh-cli repair: " << input << " -> " << output << ": "
              << result.changes.size() << (result.changes.size() == 1 ? " change" : " changes")
              << (errors ? ", " + std::to_string(errors) + " errors left" : std::string(", valid"))
              << "\n";
  return errors ? kExitBadInput : kExitOk;
}

}  // namespace

Command repairCommand() {
  CommandSpec spec{
      .name = "repair",
      .positionals = "IN",
      .summary = "fix coincident vertices, crossings, overlaps, spikes and gaps in a domain",
      .minPositionals = 1,
      .maxPositionals = 1,
      .options = {{"--output", "OUT", "the repaired domain to write, by extension", "-o"},
                  {"--tolerance", "T", "join loose ends closer than T (default 0: no gaps closed)"},
                  {"--json", "", "print the changes and what is left as one JSON object"},
                  projectionOption()},
      .details =
          "Merges coincident vertices, removes zero-length and repeated segments, splits\n"
          "crossing segments at their crossing and segments at the vertices inside them,\n"
          "merges overlapping collinear runs, removes the out-and-back spikes left behind, and\n"
          "joins loose ends closer than T. Prints every change, located, with the input's ids;\n"
          "then any error left. A valid domain is written unchanged. Exit status 0 when the\n"
          "result is valid, 1 when errors remain (the partly repaired domain is still written).",
  };
  return {spec, runRepair};
}

}  // namespace fm::cli
