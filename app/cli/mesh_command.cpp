// frontmesh-cli mesh: validate a domain, mesh it, optionally clean up, write the mesh.
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "app/cli/commands.h"
#include "app/cli/improve_report_json.h"
#include "app/cli/interrupt.h"
#include "app/cli/read_options.h"
#include "core/io/file_io.h"
#include "core/io/step_trace.h"
#include "core/io/text_io.h"
#include "core/operation/stopwatch.h"
#include "core/pipeline/make_mesher.h"
#include "core/pipeline/mesh_pipeline.h"
#include "core/quality/quality_stats.h"

namespace fm::cli {

namespace {

// A default for the help text: 20000, 1, 0.5.
std::string shortNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

nlohmann::json qualitySummary(const TriMesh& mesh) {
  auto summary = [&](Metric metric) {
    const QualitySummary q =
        summarizeQuality(qualityValues(mesh, metric), defaultThreshold(metric));
    return nlohmann::json{
        {"min", q.min}, {"mean", q.mean},           {"max", q.max},
        {"p1", q.p1},   {"threshold", q.threshold}, {"worse_than_threshold", q.worse(metric)}};
  };
  return {{"radius_ratio", summary(Metric::RadiusRatio)},
          {"min_angle", summary(Metric::MinAngle)},
          {"max_angle", summary(Metric::MaxAngle)}};
}

// The cut tree and the quality of the leaves' triangles against the merges' (seed 000, slide 27),
// by the triangles' tags; after the cleanup, which moves vertices but keeps the tags.
nlohmann::json partitionSummary(const PartitionTree& tree, const MeshOptions& options,
                                const TriMesh& mesh) {
  std::vector<double> leaf, merge;
  const std::vector<double> rho = qualityValues(mesh, Metric::RadiusRatio);
  for (size_t t = 0; t < rho.size(); ++t) {
    const int tag = mesh.tags[t];
    const bool isLeaf = tag >= 1 && tag <= tree.size() && tree.node(tag).leaf();
    (isLeaf ? leaf : merge).push_back(rho[t]);
  }
  auto part = [](const std::vector<double>& values) {
    const QualitySummary q = summarizeQuality(values, defaultThreshold(Metric::RadiusRatio));
    return nlohmann::json{{"triangles", values.size()},
                          {"radius_ratio", {{"min", q.min}, {"mean", q.mean}, {"p1", q.p1}}}};
  };
  int seeded = 0;
  for (const PartitionNode& node : tree.nodes) seeded += node.seeded ? 1 : 0;
  return {{"leaf_triangles", options.partition.leafTriangles},
          {"empty_zone", options.partition.emptyZone},
          {"threads", options.threads},
          {"nodes", tree.size()},
          {"leaves", tree.leafCount()},
          {"seeded_leaves", seeded},
          {"depth", tree.maxDepth()},
          {"leaf_zones", part(leaf)},
          {"merge_zones", part(merge)}};
}

// Ruppert's counts and every triangle left below the angle bound with its cause (the input
// angle that forces it), mesh vertex ids.
nlohmann::json delaunaySummary(const DelaunayReport& report) {
  nlohmann::json below = nlohmann::json::array();
  int forced = 0;
  for (const SmallAngleTriangle& t : report.belowBound) {
    nlohmann::json entry = {{"corners", t.corners}, {"min_angle", t.minAngle}};
    if (t.inputVertex >= 0) {
      entry["cause"] = "input angle";
      entry["input_vertex"] = t.inputVertex;
      entry["input_angle"] = t.inputAngle;
      ++forced;
    } else if (t.blockedByShortPiece) {
      entry["cause"] = "segment piece too short to split";
    } else {
      entry["cause"] = "none found";
    }
    below.push_back(std::move(entry));
  }
  return {{"input_vertices", report.inputVertices},
          {"duplicate_vertices", report.duplicateVertices},
          {"steiner_points", report.steinerPoints},
          {"segment_splits", report.segmentSplits},
          {"circumcentres", report.circumcentres},
          {"rejected_centres", report.rejectedCentres},
          {"unsplittable_pieces", report.unsplittablePieces},
          {"smoothed", report.smoothed},
          {"min_angle_bound", report.minAngleBound},
          {"below_bound", report.belowBound.size()},
          {"below_bound_forced_by_input_angle", forced},
          {"below_bound_triangles", std::move(below)}};
}

int runMesh(const Arguments& args) {
  const std::string input = args.positionals().at(0);
  const std::string output = args.value("--output");
  if (output.empty()) throw UsageError("'mesh' needs an output file: -o OUT");

  const auto readStart = std::chrono::steady_clock::now();
  Project project = readFile(input, readOptions(args));
  const double readSeconds = secondsSince(readStart);

  MeshOptions options = project.options;
  if (args.has("--algorithm")) {
    const auto algorithm = parseAlgorithm(args.value("--algorithm"));
    if (!algorithm) throw UsageError("unknown algorithm '" + args.value("--algorithm") + "'");
    options.algorithm = *algorithm;
  }
  if (args.has("--size")) {
    if (args.value("--size") == "auto" || args.value("--size") == "hybrid") {
      options.size.automatic = true;
      options.size.hybrid = args.value("--size") == "hybrid";
    } else {
      const double h = args.number("--size", 0.0);
      if (!(h > 0)) throw UsageError("option --size expects a positive size, 'auto' or 'hybrid'");
      options.size.automatic = false;
      options.size.h = h;
    }
  }
  if (args.has("--no-cleanup")) options.cleanup = false;
  if (args.has("--keep-boundary")) options.keepBoundary = true;
  if (args.has("--leaf-size")) {
    options.partition.leafTriangles = args.number("--leaf-size", 0.0);
    if (!(options.partition.leafTriangles >= 1))
      throw UsageError("option --leaf-size expects a triangle count of at least 1");
  }
  if (args.has("--empty-zone")) {
    options.partition.emptyZone = args.number("--empty-zone", -1.0);
    if (!(options.partition.emptyZone >= 0))
      throw UsageError("option --empty-zone expects a width of at least 0 local sizes");
  }
  if (args.has("--threads")) {
    options.threads = args.integer("--threads", -1);
    if (options.threads < 0)
      throw UsageError("option --threads expects 0 (all hardware threads) or a positive count");
  }
  if (args.has("--max-triangles")) {
    options.maxTriangles = args.number("--max-triangles", -1.0);
    if (!(options.maxTriangles >= 1))
      throw UsageError("option --max-triangles expects a triangle count of at least 1");
  }
  if (args.has("--force")) options.maxTriangles = 0;
  if (options.algorithm != Algorithm::DivideAndConquer &&
      (args.has("--leaf-size") || args.has("--empty-zone")))
    throw UsageError("--leaf-size and --empty-zone apply to --algorithm dc only");
  if (options.size.hybrid && options.algorithm != Algorithm::AdvancingFront &&
      options.algorithm != Algorithm::DivideAndConquer)
    throw UsageError("--size hybrid sizes the front: use it with --algorithm af or dc");
  WriteOptions writeOptions;
  writeOptions.threads = options.threads;
  if (args.has("--binary")) {
    if (extensionOf(output) != ".msh") throw UsageError("--binary applies to a .msh output only");
    writeOptions.mshBinary = true;
  }
  if (options.algorithm != Algorithm::AdvancingFront && args.has("--trace"))
    throw UsageError("--trace records advancing-front steps: use it with --algorithm af");
  if (args.has("--min-angle")) {
    options.delaunay.minAngle = args.number("--min-angle", -1.0);
    if (!(options.delaunay.minAngle >= 0 && options.delaunay.minAngle <= kMaxRefinementAngle))
      throw UsageError("option --min-angle expects an angle from 0 to " +
                       shortNumber(kMaxRefinementAngle) + " degrees");
  }
  if (args.has("--max-area")) {
    options.delaunay.maxArea = args.number("--max-area", -1.0);
    if (!(options.delaunay.maxArea > 0))
      throw UsageError("option --max-area expects a positive area");
  }
  if (options.algorithm == Algorithm::ConstrainedDelaunay &&
      (args.has("--min-angle") || args.has("--max-area")))
    throw UsageError("cdt adds no points: --min-angle and --max-area need ruppert, af or dc");
  if ((options.algorithm == Algorithm::AdvancingFront ||
       options.algorithm == Algorithm::DivideAndConquer) &&
      (args.has("--min-angle") || args.has("--max-area")))
    options.minAngleGuarantee = true;

  // --threads bounds every parallel part of the run: meshing, cleanup, writing, the statistics.
  std::optional<tbb::global_control> threadLimit;
  if (options.threads > 0)
    threadLimit.emplace(tbb::global_control::max_allowed_parallelism,
                        static_cast<size_t>(options.threads));

  MeshPlan plan = planMesh(project.domain, options);
  std::ofstream traceFile;
  std::unique_ptr<StepTraceWriter> trace;
  StepObserver observer;
  if (args.has("--trace") && plan.ok()) {
    traceFile.open(args.value("--trace"));
    if (!traceFile) {
      std::cerr << "frontmesh-cli mesh: cannot write the trace " << args.value("--trace") << "\n";
      return kExitBadInput;
    }
    trace = std::make_unique<StepTraceWriter>(traceFile);
    // The front starts on the domain meshed: the input with its long segments split.
    std::vector<Vec2> points;
    for (const DomainVertex& v : plan.setup->domain->vertices) points.push_back(v.position);
    std::vector<DirectedEdge> front;
    for (const auto& be : plan.setup->topology->boundaryEdges) front.push_back(be.edge);
    trace->writeHeader(points, front);
    observer = [&](const StepEvent& event) { trace->write(event); };
  }

  MeshResult result = meshDomain(std::move(plan), interruptToken(), {}, observer);
  for (const DomainIssue& issue : result.issues)
    std::cerr << input << ": "
              << (issue.severity == DomainIssue::Severity::Error ? "error: " : "warning: ")
              << issue.message(project.domain.idBase) << "\n";
  if (result.status == MeshResult::Status::InvalidDomain) return kExitBadInput;
  if (result.status == MeshResult::Status::Cancelled) {
    std::cerr << input << ": meshing interrupted; nothing written" << std::endl;
    std::_Exit(kExitInterrupted);  // now: freeing a big partial mesh takes a while
  }
  if (result.error && result.error->kind == OperationError::Kind::TooLarge) {
    std::cerr << input << ": " << result.error->message
              << "; --force meshes it anyway, a larger --size or --max-area makes fewer\n";
    return kExitBadInput;
  }
  if (result.status != MeshResult::Status::Ok) {
    std::cerr << input << ": meshing failed: "
              << (result.error ? result.error->numbered(project.domain.idBase)
                               : std::string("cancelled"));
    if (result.error && !result.error->vertices.empty())
      std::cerr << " (at (" << result.error->where.x() << ", " << result.error->where.y() << "))";
    std::cerr << "\n";
    return kExitBadInput;
  }

  const auto writeStart = std::chrono::steady_clock::now();
  Project out;
  out.domain = project.domain;
  out.options = options;
  out.mesh = std::move(result.mesh);
  writeFile(output, out, writeOptions);
  const double writeSeconds = secondsSince(writeStart);

  if (args.has("--stats")) {
    const TriMesh& mesh = *out.mesh;
    const PhaseTimes& s = result.seconds;
    nlohmann::json stats = {
        {"input", input},
        {"output", output},
        {"algorithm", algorithmName(options.algorithm)},
        {"size", options.size.automatic ? nlohmann::json(options.size.hybrid ? "hybrid" : "auto")
                                        : nlohmann::json(options.size.h)},
        {"cleanup", options.cleanup},
        {"triangles", mesh.numTriangles()},
        {"vertices", mesh.numPoints()},
        {"steps", result.steps},
        {"fallback_steps", result.fallbackSteps},
        {"keep_boundary", options.keepBoundary},
        {"split_segments", result.splitSegments},
        {"added_boundary_vertices", result.addedBoundaryVertices},
        {"seconds",
         {{"read", readSeconds},
          {"validate", s.validate},
          {"sizing", s.sizing},
          {"mesh", s.mesh},
          {"verify", s.verify},
          {"cleanup", s.cleanup},
          {"guarantee", s.guarantee},
          {"write", writeSeconds},
          {"total", readSeconds + s.validate + s.sizing + s.mesh + s.verify + s.cleanup +
                        s.guarantee + writeSeconds}}},
        {"quality", qualitySummary(mesh)}};
    if (result.cleanupReport) stats["cleanup_report"] = improveReportJson(*result.cleanupReport);
    if (result.partition) stats["partition"] = partitionSummary(*result.partition, options, mesh);
    if (result.delaunay) stats["delaunay"] = delaunaySummary(*result.delaunay);
    if (result.hybrid)
      stats["hybrid"] = {{"rounds", result.hybrid->rounds},
                         {"converged", result.hybrid->converged},
                         {"centroids", result.hybrid->centroids},
                         {"flips", result.hybrid->flips},
                         {"rejected_moves", result.hybrid->rejectedMoves},
                         {"last_move", result.hybrid->lastMove},
                         {"last_size_change", result.hybrid->lastSizeChange}};
    std::cout << stats.dump() << "\n";
  }
  if (traceFile.is_open()) {
    traceFile.close();  // exitWithoutTeardown flushes only the standard streams
    if (!traceFile) {
      std::cerr << "frontmesh-cli mesh: cannot write the trace " << args.value("--trace") << "\n";
      return kExitBadInput;
    }
  }
  exitWithoutTeardown(kExitOk);
}

}  // namespace

Command meshCommand() {
  return {{"mesh",
           "IN",
           "mesh a domain (.poly, .msh boundary, .fmproj) and write the mesh",
           1,
           1,
           {{"--output", "OUT", "the mesh to write, by extension (.msh, .ele, .fmproj, ...)", "-o"},
            {"--algorithm", "af|dc|cdt|ruppert|hybrid",
             "the mesher: af (advancing front, the default), dc (divide and conquer: parallel "
             "leaves sewn by merges), cdt (constrained Delaunay, no new points), ruppert "
             "(Delaunay refinement) or hybrid (centroids into the boundary's CDT, Laplace "
             "smoothing of nodes and sizes, Delaunay flips, round after round)"},
            {"--min-angle", "D",
             "ruppert: the smallest angle wanted, 0 to " + shortNumber(kMaxRefinementAngle) +
                 " degrees (default " + shortNumber(DelaunayOptions{}.minAngle) +
                 "); af, dc: refine the triangles below D after the cleanup (off by default)"},
            {"--max-area", "A",
             "ruppert (af, dc: with the --min-angle pass): the largest triangle area (a .poly "
             "region's own applies too)"},
            {"--size", "H|auto|hybrid",
             "uniform element size H, auto from the boundary (default), or (af, dc) hybrid: "
             "the hybrid's converged size field"},
            {"--no-cleanup", "", "skip the light smoothing-and-flips pass"},
            {"--keep-boundary", "",
             "keep every boundary segment whole (by default segments longer than the local "
             "size are split into equal pieces)"},
            {"--leaf-size", "N",
             "dc: cut boxes until each should hold at most N triangles (default " +
                 shortNumber(PartitionOptions{}.leafTriangles) + ")"},
            {"--empty-zone", "W",
             "dc: leave W local sizes empty beside each cut, for the merges (default " +
                 shortNumber(PartitionOptions{}.emptyZone) + ")"},
            {"--threads", "N",
             "at most N worker threads (default 0: all): dc's leaves, the cleanup and the "
             "writing; the output is the same for any N"},
            {"--binary", "", "write a .msh output as binary 4.1 (Gmsh reads it)"},
            {"--trace", "FILE", "write one JSON line per advancing-front step"},
            {"--max-triangles", "N",
             "refuse a run expected to make more than N triangles (default " +
                 shortNumber(MeshOptions{}.maxTriangles) + ")"},
            {"--force", "", "mesh however many triangles the sizes ask for"},
            {"--stats", "",
             "one JSON object: counts, seconds per phase, quality, cleanup report; ruppert: "
             "Steiner points and the triangles left below the angle bound with their cause"},
            projectionOption()},
           "Mesh vertices 0..n-1 are the domain's vertices. With af and dc a segment longer than\n"
           "the local size (1.5 times it or more) is split into the nearest number of equal\n"
           "pieces, whose new vertices follow the domain's and take the segment's marker;\n"
           "--keep-boundary keeps every segment whole. --stats counts the split segments and the\n"
           "vertices added. Exit 1 with located messages on an invalid domain.\n"
           "With --algorithm dc every triangle's tag (the .msh element tag) is the partition\n"
           "node that made it, and the mesh is the same for any --threads.\n"
           "cdt, ruppert and hybrid skip the light cleanup, which would undo their Delaunay\n"
           "property. hybrid keeps the input's boundary points."},
          runMesh};
}

}  // namespace fm::cli
