// frontmesh-cli simplify: removes the vertices of over-detailed outlines that lie within a
// tolerance of their neighbours' chord (Douglas-Peucker), never letting the boundary cross.
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/read_options.h"
#include "core/domain/simplify.h"
#include "core/domain/validate.h"
#include "core/io/file_io.h"

namespace fm::cli {

namespace {

int runSimplify(const Arguments& args) {
  const std::string input = args.positionals().at(0);
  const std::string output = args.value("--output");
  if (output.empty()) throw UsageError("'simplify' needs an output file: -o OUT");
  SimplifyOptions options;
  options.tolerance = args.number("--tolerance", 0.0);
  if (!(options.tolerance > 0) || !std::isfinite(options.tolerance))
    throw UsageError("'simplify' needs --tolerance T, a distance above 0");
  options.keepAngle = args.number("--keep-angle", 0.0);
  if (!(options.keepAngle >= 0 && options.keepAngle <= 180))
    throw UsageError("option --keep-angle expects degrees from 0 to 180");

  Project project = readFile(input, readOptions(args));
  const int base = project.domain.idBase;
  if (const std::vector<DomainIssue> issues = validate(project.domain); hasErrors(issues)) {
    for (const DomainIssue& i : issues)
      if (i.isError()) std::cerr << input << ": error: " << i.message(base) << "\n";
    std::cerr << "frontmesh-cli simplify: " << input
              << " is not a valid domain; run 'frontmesh-cli repair' first\n";
    return kExitBadInput;
  }
  const size_t before = project.domain.vertices.size();
  const SimplifyResult result = simplifyDomain(project.domain, options);
  project.domain = result.domain;
  project.mesh.reset();  // a mesh of the old boundary does not fit the new one
  writeFile(output, project);
  if (args.has("--json")) {
    std::cout << nlohmann::ordered_json{{"file", input},
                                        {"output", output},
                                        {"vertices_before", before},
                                        {"vertices_after", result.domain.vertices.size()},
                                        {"removed_vertices", result.removedVertices},
                                        {"simplified_chains", result.simplifiedChains},
                                        {"restored_for_crossings", result.restoredForCrossings}}
                     .dump(2)
              << "\n";
  } else {
    std::cerr << "frontmesh-cli simplify: " << input << " -> " << output << ": "
              << result.removedVertices << " of " << before << " vertices removed from "
              << result.simplifiedChains << (result.simplifiedChains == 1 ? " chain" : " chains");
    if (result.restoredForCrossings > 0)
      std::cerr << ", " << result.restoredForCrossings << " kept to avoid crossings";
    std::cerr << "\n";
  }
  return kExitOk;
}

}  // namespace

Command simplifyCommand() {
  CommandSpec spec{
      .name = "simplify",
      .positionals = "IN",
      .summary = "remove the vertices of over-detailed outlines within a tolerance",
      .minPositionals = 1,
      .maxPositionals = 1,
      .options = {{"--output", "OUT", "the simplified domain to write, by extension", "-o"},
                  {"--tolerance", "T", "the largest distance of a removed vertex from its chord"},
                  {"--keep-angle", "DEG", "keep corners sharper than DEG degrees (default 0)"},
                  {"--json", "", "print the counts as one JSON object"},
                  projectionOption()},
      .details =
          "Douglas-Peucker on every loop and chain of segments. Chain ends, branch points,\n"
          "vertices where the segment marker changes or with a target size, and corners\n"
          "sharper than --keep-angle stay. Where a shortened segment would cross or touch\n"
          "another, or sweep over a vertex, hole or region point, vertices come back until\n"
          "nothing does, so a valid domain stays valid and every loop keeps its side.\n"
          "Exit status 1 when the input is not a valid domain (repair it first).",
  };
  return {spec, runSimplify};
}

}  // namespace fm::cli
