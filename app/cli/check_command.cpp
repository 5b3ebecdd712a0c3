// frontmesh-cli check: validates a domain (and a mesh, when the file holds one).
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/read_options.h"
#include "core/domain/domain_topology.h"
#include "core/domain/validate.h"
#include "core/io/file_io.h"
#include "core/mesh/verify_topology.h"

namespace fm::cli {

namespace {

std::vector<int> shifted(const std::vector<int>& ids, int base) {
  std::vector<int> out;
  for (int id : ids) out.push_back(id + base);
  return out;
}

nlohmann::ordered_json issueJson(const DomainIssue& issue, int base) {
  return {{"kind", issueKindName(issue.kind)},
          {"severity", severityName(issue.severity)},
          {"message", issue.message(base)},
          {"segments", shifted(issue.segments, base)},
          {"vertices", shifted(issue.vertices, base)},
          {"holes", shifted(issue.holes, base)},
          {"regions", shifted(issue.regions, base)},
          {"point", {issue.point.x(), issue.point.y()}}};
}

nlohmann::ordered_json meshIssueJson(const TopologyIssue& issue) {
  return {{"kind", topologyIssueKindName(issue.kind)},
          {"severity", "error"},
          {"message", issue.message},
          {"triangles", issue.triangles},
          {"vertices", issue.vertices},
          {"segment", issue.segment},
          {"point", {issue.point.x(), issue.point.y()}}};
}

std::string counted(size_t n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

int runCheck(const Arguments& args) {
  const std::string input = args.positionals().at(0);
  const Project project = readFile(input, readOptions(args));
  const Domain& domain = project.domain;
  const std::vector<DomainIssue> issues = validate(domain);
  size_t errors = 0, warnings = 0;
  for (const DomainIssue& i : issues) (i.isError() ? errors : warnings) += 1;
  const bool valid = errors == 0;
  const double meshedArea = valid ? analyseTopology(domain).meshedArea : 0.0;
  // A mesh in the file is checked against its domain only when that domain is sound.
  std::optional<TopologyReport> meshReport;
  if (valid && project.mesh && project.mesh->numTriangles() > 0)
    meshReport = verifyTopology(*project.mesh, domain);
  const bool meshOk = !meshReport || meshReport->ok();
  const bool ok = valid && meshOk;

  if (args.has("--json")) {
    nlohmann::ordered_json out = {{"file", input},
                                  {"valid", ok},
                                  {"errors", errors},
                                  {"warnings", warnings},
                                  {"id_base", domain.idBase},
                                  {"vertices", domain.vertices.size()},
                                  {"segments", domain.segments.size()},
                                  {"holes", domain.holes.size()},
                                  {"regions", domain.regions.size()}};
    if (valid) out["meshed_area"] = meshedArea;
    out["issues"] = nlohmann::ordered_json::array();
    for (const DomainIssue& i : issues) out["issues"].push_back(issueJson(i, domain.idBase));
    if (meshReport) {
      out["mesh"] = {{"triangles", project.mesh->numTriangles()},
                     {"ok", meshReport->ok()},
                     {"total_issues", meshReport->totalIssues},
                     {"issues", nlohmann::ordered_json::array()}};
      for (const TopologyIssue& i : meshReport->issues)
        out["mesh"]["issues"].push_back(meshIssueJson(i));
    }
    std::cout << out.dump(2) << "\n";
    return ok ? kExitOk : kExitBadInput;
  }

  for (const DomainIssue& i : issues)
    std::cout << input << ": " << severityName(i.severity) << ": " << i.message(domain.idBase)
              << "\n";
  if (meshReport)
    for (const TopologyIssue& i : meshReport->issues)
      std::cout << input << ": error: mesh: " << i.message << "\n";
  if (!valid) {
    std::cerr << "frontmesh-cli check: " << input
              << ": invalid domain: " << counted(errors, "error", "errors") << ", "
              << counted(warnings, "warning", "warnings") << "\n";
    return kExitBadInput;
  }
  if (!meshOk) {
    std::cerr << "frontmesh-cli check: " << input << ": the mesh does not conform to its domain: "
              << counted(static_cast<size_t>(meshReport->totalIssues), "issue", "issues") << "\n";
    return kExitBadInput;
  }
  std::cout << input << ": ok: " << counted(domain.vertices.size(), "vertex", "vertices") << ", "
            << counted(domain.segments.size(), "segment", "segments") << ", "
            << counted(domain.holes.size(), "hole", "holes") << ", "
            << counted(domain.regions.size(), "region", "regions") << "; meshed area "
            << formatNumber(meshedArea);
  if (meshReport)
    std::cout << "; mesh of " << project.mesh->numTriangles() << " triangles conforms";
  if (warnings) std::cout << "; " << counted(warnings, "warning", "warnings");
  std::cout << "\n";
  return kExitOk;
}

}  // namespace

Command checkCommand() {
  CommandSpec spec{
      .name = "check",
      .positionals = "IN",
      .summary = "validate a domain (and its mesh, if the file has one)",
      .minPositionals = 1,
      .maxPositionals = 1,
      .options = {{"--json", "", "print the findings as one JSON object"}, projectionOption()},
      .details =
          "Prints each issue as 'FILE: error|warning: MESSAGE', naming the segments, vertices,\n"
          "holes or regions involved (numbered as in the file) and the point. Errors: crossing or\n"
          "overlapping segments, a vertex inside a segment, duplicate vertices, zero-length\n"
          "segments, bad indices or numbers, open chains outside the meshed region, holes\n"
          "outside the domain or on a segment, nothing to mesh. Warnings: isolated vertices,\n"
          "unused region points, and on a valid domain the input that bounds the mesh's\n"
          "quality: a corner of the meshed region under 5 degrees, a vertex nearer a segment\n"
          "it is not part of than a tenth of its spacing, a segment 100 times longer than one\n"
          "it meets. Warnings never stop meshing. A mesh in the file (.ele, .msh) must also\n"
          "conform to the domain. Exit status 1 if there is any error, 0 otherwise.",
  };
  return {spec, runCheck};
}

}  // namespace fm::cli
