// frontmesh-cli improve: smoothing, flips and local cleanup of an existing mesh.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli/commands.h"
#include "app/cli/improve_report_json.h"
#include "app/cli/interrupt.h"
#include "core/improve/improvement.h"
#include "core/improve/light_cleanup.h"
#include "core/io/file_io.h"
#include "core/operation/stopwatch.h"

namespace fm::cli {

namespace {

// Rounds of smoothing and flips at most, when both are asked for.
constexpr int kAlternatingRounds = 8;

// The stages the options ask for, in the order cleanup, smoothing, flips; the light cleanup
// when none is asked for. Smoothing and flips together alternate, round after round, until a
// round gains nothing (smoothing first: flips on a rough mesh lock in a connectivity that the
// smoothing is then stuck with).
ImproveOptions planFrom(const Arguments& args) {
  const bool any = args.has("--smooth") || args.has("--flips") || args.has("--cleanup");
  const int iterations = args.integer("--iterations", SmoothingOptions{}.iterations);
  if (iterations < 0) throw UsageError("--iterations must be 0 or more");
  const double threshold = args.number("--threshold", kPoorRadiusRatio);
  if (!(threshold >= 0.0 && threshold <= 1.0))
    throw UsageError("--threshold must be a radius ratio between 0 and 1");
  const std::string boundaryName = args.value("--boundary", "fixed");
  const auto boundary = parseBoundaryMode(boundaryName);
  if (!boundary) throw UsageError("--boundary must be fixed or slide, not '" + boundaryName + "'");

  if (!any) {
    LightCleanupOptions light;
    light.sweeps = args.has("--iterations") ? iterations : light.sweeps;
    light.boundary = *boundary;
    light.reportThreshold = threshold;
    return lightCleanupPlan(light);
  }
  ImproveOptions plan;
  plan.reportThreshold = threshold;
  if (args.has("--cleanup")) plan.stages.push_back(CleanupOptions{});
  if (args.has("--smooth")) {
    const std::string name = args.value("--smooth");
    const auto method = parseSmoothingMethod(name);
    if (!method)
      throw UsageError("--smooth must be laplace, smart, weighted, optimize or spring, not '" +
                       name + "'");
    SmoothingOptions smoothing;
    smoothing.method = *method;
    smoothing.iterations = iterations;
    smoothing.boundary = *boundary;
    plan.stages.push_back(smoothing);
  }
  if (args.has("--flips")) {
    const std::string name = args.value("--flips");
    const auto criterion = parseFlipCriterion(name);
    if (!criterion || *criterion == FlipCriterion::Valence)
      throw UsageError("--flips must be delaunay, maxmin or minmax, not '" + name + "'");
    FlipOptions flips;
    flips.criterion = *criterion;
    plan.stages.push_back(flips);
  }
  if (args.has("--flips") && args.has("--smooth")) plan.maxRounds = kAlternatingRounds;
  return plan;
}

std::string qualityRow(const std::string& label, const QualitySnapshot& q) {
  char row[160];
  std::snprintf(row, sizeof row, "  %-26s %8.4f %9.4f %9.2f %9.2f %9d %9d\n", label.c_str(),
                q.minRadiusRatio, q.meanRadiusRatio, q.minAngle, q.maxAngle, q.belowThreshold,
                q.inverted);
  return row;
}

// The report for a reader: one row before, one after each stage, then what the run did.
void printSummary(std::ostream& out, const std::string& input, const std::string& output,
                  const TriMesh& mesh, const ImproveReport& report) {
  char threshold[32];
  std::snprintf(threshold, sizeof threshold, "rho<%g", report.before.threshold);
  char header[160];
  std::snprintf(header, sizeof header, "  %-26s %8s %9s %9s %9s %9s %9s\n", "", "min rho",
                "mean rho", "min angle", "max angle", threshold, "inverted");
  out << input << " -> " << output << ": " << mesh.numTriangles() << " triangles, "
      << mesh.numPoints() << " vertices\n"
      << header << qualityRow("before", report.before);
  for (const StageReport& stage : report.stages)
    out << qualityRow("after " + stage.name, stage.after);
  const ImproveCounts& c = report.counts;
  out << "  " << c.moves << " moves (" << c.rejectedMoves << " refused), " << c.flips << " flips, "
      << c.collapses << " edge collapses, " << c.vertexRemovals << " vertex removals in "
      << report.steps << " steps\n";
}

int runImprove(const Arguments& args) {
  const std::string input = args.positionals().at(0);
  const std::string output = args.value("--output");
  if (output.empty()) throw UsageError("improve needs an output file: -o OUT");
  const ImproveOptions plan = planFrom(args);

  auto start = std::chrono::steady_clock::now();
  Project project = readFile(input);
  const double readSeconds = secondsSince(start);
  if (!project.mesh || project.mesh->numTriangles() == 0) {
    std::cerr << "frontmesh-cli improve: " << input
              << ": holds no triangles to improve (mesh it first with 'frontmesh-cli mesh')\n";
    return kExitBadInput;
  }
  TriMesh& mesh = *project.mesh;
  const ImproveReport report = improveMesh(mesh, plan, interruptToken());
  if (interruptToken().cancelled()) {
    std::cerr << "frontmesh-cli improve: " << input << ": interrupted; nothing written"
              << std::endl;
    std::_Exit(kExitInterrupted);  // now: freeing a big mesh takes a while
  }

  start = std::chrono::steady_clock::now();
  writeFile(output, project);
  const double writeSeconds = secondsSince(start);

  if (args.has("--stats")) {
    nlohmann::ordered_json stats = {{"input", input},
                                    {"output", output},
                                    {"vertices", mesh.numPoints()},
                                    {"triangles", mesh.numTriangles()}};
    const nlohmann::ordered_json reportJson = improveReportJson(report);
    for (const auto& [key, value] : reportJson.items()) stats[key] = value;
    stats["seconds"] = {
        {"read", readSeconds}, {"improve", report.seconds}, {"write", writeSeconds}};
    std::cout << stats.dump() << "\n";
  } else {
    printSummary(std::cout, input, output, mesh, report);
  }
  exitWithoutTeardown(kExitOk);
}

}  // namespace

Command improveCommand() {
  char defaultThreshold[32];
  std::snprintf(defaultThreshold, sizeof defaultThreshold, "%g", kPoorRadiusRatio);
  CommandSpec spec;
  spec.name = "improve";
  spec.positionals = "MESH";
  spec.summary = "improve a mesh by smoothing, edge flips and local cleanup";
  spec.minPositionals = 1;
  spec.maxPositionals = 1;
  spec.options = {
      {"--output", "OUT", "the improved mesh (required)", "-o"},
      {"--smooth", "METHOD", "laplace, smart, weighted, optimize or spring"},
      {"--iterations", "N",
       "smoothing sweeps (default " + std::to_string(SmoothingOptions{}.iterations) + ")"},
      {"--flips", "CRITERION", "delaunay, maxmin or minmax"},
      {"--cleanup", "", "collapse tiny edges, remove valence-3 nodes, balance valences"},
      {"--boundary", "fixed|slide", "boundary vertices stay, or slide along straight segments"},
      {"--threshold", "T",
       std::string("the report counts radius ratios below T (default ") + defaultThreshold + ")"},
      {"--stats", "", "print one JSON object (quality before, after each stage, counts, seconds)"},
  };
  spec.details =
      "Stages run in the order cleanup, flips, smoothing. With none of --smooth, --flips and\n"
      "--cleanup, the light cleanup runs: max-min angle flips, smart Laplacian sweeps, flips.\n"
      "Vertices on the boundary (edges with one triangle, and the file's line elements) and on\n"
      "interior segments stay fixed unless --boundary slide; segments never flip.";
  return {spec, runImprove};
}

}  // namespace fm::cli
