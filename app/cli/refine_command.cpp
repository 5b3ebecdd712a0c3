// frontmesh-cli refine: h-refinement of marked triangles (Rivara bisection or red-green).
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "app/cli/commands.h"
#include "core/io/file_io.h"
#include "core/mesh/verify_topology.h"
#include "core/operation/stopwatch.h"
#include "core/quality/quality_stats.h"
#include "core/refine/mesh_refiner.h"
#include "core/refine/refine_marks.h"

namespace fm::cli {

namespace {

nlohmann::json qualityOf(const TriMesh& mesh) {
  const QualitySummary rho = summarizeQuality(qualityValues(mesh, Metric::RadiusRatio),
                                              defaultThreshold(Metric::RadiusRatio));
  const QualitySummary angle =
      summarizeQuality(qualityValues(mesh, Metric::MinAngle), defaultThreshold(Metric::MinAngle));
  return {{"radius_ratio", {{"min", rho.min}, {"mean", rho.mean}}},
          {"min_angle", {{"min", angle.min}, {"mean", angle.mean}}}};
}

int runRefine(const Arguments& args) {
  const std::string input = args.positionals().at(0);
  const std::string output = args.value("--output");
  if (output.empty()) throw UsageError("refine needs an output file: -o OUT");
  const std::string methodName = args.value("--method", "rivara");
  const auto method = parseRefineMethod(methodName);
  if (!method) throw UsageError("--method must be rivara or red-green, not '" + methodName + "'");
  if (!args.has("--mark")) throw UsageError("refine needs the triangles to refine: --mark RULE");
  MarkRule rule;
  try {
    rule = parseMarkRule(args.value("--mark"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const int times = args.integer("--times", 1);
  if (times < 1) throw UsageError("--times must be 1 or more");

  auto start = std::chrono::steady_clock::now();
  Project project = readFile(input);
  const double readSeconds = secondsSince(start);
  if (!project.mesh || project.mesh->numTriangles() == 0) {
    std::cerr << "frontmesh-cli refine: " << input
              << ": holds no triangles to refine (mesh it first with 'frontmesh-cli mesh')\n";
    return kExitBadInput;
  }
  const nlohmann::json before = qualityOf(*project.mesh);
  const int trianglesBefore = project.mesh->numTriangles();
  start = std::chrono::steady_clock::now();
  MeshRefiner refiner(std::move(*project.mesh));
  nlohmann::json passes = nlohmann::json::array();
  for (int pass = 0; pass < times; ++pass) {
    std::vector<char> marks;
    try {
      marks = applyMarkRule(refiner.mesh(), rule);
    } catch (const std::invalid_argument& e) {
      std::cerr << "frontmesh-cli refine: " << input << ": " << e.what() << "\n";
      return kExitBadInput;
    }
    const RefineReport r = refiner.refine(marks, *method);
    passes.push_back({{"marked", r.marked},
                      {"split", r.split},
                      {"added_vertices", r.addedVertices},
                      {"glued", r.glued},
                      {"triangles", r.trianglesAfter}});
  }
  project.mesh = refiner.takeMesh();
  const double refineSeconds = secondsSince(start);
  if (!project.domain.vertices.empty()) {
    const TopologyReport report = verifyTopology(*project.mesh, project.domain);
    if (!report.ok()) {
      std::cerr << "frontmesh-cli refine: " << input
                << ": the refined mesh does not conform to the domain: " << report.summary(3)
                << "\n";
      return kExitBadInput;
    }
  }
  start = std::chrono::steady_clock::now();
  writeFile(output, project);
  const double writeSeconds = secondsSince(start);

  const nlohmann::json after = qualityOf(*project.mesh);
  if (args.has("--stats")) {
    nlohmann::ordered_json stats = {
        {"input", input},
        {"output", output},
        {"method", refineMethodName(*method)},
        {"mark", args.value("--mark")},
        {"triangles_before", trianglesBefore},
        {"triangles", project.mesh->numTriangles()},
        {"vertices", project.mesh->numPoints()},
        {"passes", passes},
        {"quality_before", before},
        {"quality", after},
        {"seconds", {{"read", readSeconds}, {"refine", refineSeconds}, {"write", writeSeconds}}}};
    std::cout << stats.dump() << "\n";
  } else {
    std::cout << input << " -> " << output << ": " << trianglesBefore << " -> "
              << project.mesh->numTriangles() << " triangles; min angle "
              << before["min_angle"]["min"].get<double>() << " -> "
              << after["min_angle"]["min"].get<double>() << " degrees\n";
  }
  return kExitOk;
}

}  // namespace

Command refineCommand() {
  CommandSpec spec;
  spec.name = "refine";
  spec.positionals = "MESH";
  spec.summary = "refine marked triangles (Rivara bisection or red-green), conforming";
  spec.minPositionals = 1;
  spec.maxPositionals = 1;
  spec.options = {
      {"--output", "OUT", "the refined mesh (required)", "-o"},
      {"--method", "rivara|red-green",
       "rivara: longest-edge bisection with propagation (default); red-green: regular "
       "refinement, closed by bisections"},
      {"--mark", "RULE",
       "the triangles to refine: quality<T (radius ratio below T), angle<D (smallest angle "
       "below D degrees), box:x0,y0,x1,y1 (centroid inside), ids:i,j,... (from 0)"},
      {"--times", "N", "refine N times, marking again each time (default 1)"},
      {"--stats", "", "print one JSON object (counts per pass, quality before and after)"},
  };
  spec.details =
      "The refinement is edge-conforming: every triangle it leaves with a midpoint on an edge\n"
      "is split too. Boundary segments split at their midpoints keep their markers. Rivara's\n"
      "smallest angle is at least half the input's; repeated red-green (--times) glues its\n"
      "green pairs back before splitting them, so it does not degrade either.";
  return {spec, runRefine};
}

}  // namespace fm::cli
