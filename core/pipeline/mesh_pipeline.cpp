#include "core/pipeline/mesh_pipeline.h"

#include <tbb/task_arena.h>

#include <chrono>
#include <cstdio>

#include "core/domain/validate.h"
#include "core/front/advancing_front.h"
#include "core/hybrid/hybrid_mesher.h"
#include "core/improve/light_cleanup.h"
#include "core/mesh/verify_topology.h"
#include "core/partition/divide_and_conquer.h"
#include "core/pipeline/make_mesher.h"

namespace fm {

namespace {

class Stopwatch {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return seconds;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

MeshResult meshDomain(const Domain& domain, const MeshOptions& options, const CancelToken& cancel,
                      const ProgressSink& progress, const StepObserver& observer) {
  return meshDomain(planMesh(domain, options), cancel, progress, observer);
}

MeshResult meshDomain(MeshPlan plan, const CancelToken& cancel, const ProgressSink& progress,
                      const StepObserver& observer) {
  MeshResult result;
  result.issues = std::move(plan.issues);
  result.seconds.validate = plan.validateSeconds;
  if (hasErrors(result.issues)) {
    result.status = MeshResult::Status::InvalidDomain;
    return result;
  }
  if (!plan.optionProblems.empty()) {
    result.status = MeshResult::Status::Failed;
    result.error = operationError(OperationError::Kind::InvalidOptions,
                                  plan.optionProblems.front().message, Vec2(0, 0));
    return result;
  }
  result.seconds.sizing = plan.sizingSeconds;
  result.splitSegments = plan.splitSegments;
  result.addedBoundaryVertices = plan.addedBoundaryVertices;
  result.meshedDomain = plan.setup->domain;
  const MeshOptions& options = plan.setup->options;
  if (options.maxTriangles > 0 && plan.expectedTriangles > options.maxTriangles) {
    result.status = MeshResult::Status::Failed;
    char text[160];
    std::snprintf(
        text, sizeof text,
        "the sizes or area bounds would make about %.3g triangles, more than the limit of %.3g",
        plan.expectedTriangles, options.maxTriangles);
    result.error = operationError(OperationError::Kind::TooLarge, text, Vec2(0, 0));
    return result;
  }

  Stopwatch clock;
  std::unique_ptr<Operation> mesher = makeMesher(*plan.setup);
  mesher->setRecording(static_cast<bool>(observer));
  const RunOutcome outcome = runToEnd(*mesher, cancel, progress, observer);
  result.steps = outcome.steps;
  if (auto* dc = dynamic_cast<DivideAndConquer*>(mesher.get())) {
    result.steps = dc->frontSteps();
    result.fallbackSteps = dc->fallbackSteps();
    result.partition = dc->tree();
    result.mesh = dc->takeMesh();
  } else if (auto* af = dynamic_cast<AdvancingFront*>(mesher.get())) {
    result.fallbackSteps = af->fallbackSteps();
    result.mesh = af->takeMesh();
  } else if (auto* hybrid = dynamic_cast<HybridMesher*>(mesher.get())) {
    result.hybrid = hybrid->report();
    result.mesh = hybrid->mesh();
  } else if (auto* delaunay = dynamic_cast<DelaunayMesher*>(mesher.get())) {
    result.delaunay = delaunay->report();
    result.mesh = delaunay->mesh();
  } else {
    result.mesh = mesher->mesh();
  }
  result.seconds.mesh = clock.lap();
  if (outcome.status == RunOutcome::Status::Cancelled) {
    result.status = MeshResult::Status::Cancelled;
    return result;
  }
  if (outcome.status == RunOutcome::Status::Failed) {
    result.status = MeshResult::Status::Failed;
    result.error = outcome.error;
    return result;
  }

  // The passes after the mesher run on the run's threads (the same results for any count).
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  if (options.verify) {
    TopologyReport report;
    arena.execute([&] { report = verifyTopology(result.mesh, *plan.setup->domain); });
    result.seconds.verify = clock.lap();
    if (!report.ok()) {
      const TopologyIssue& first = report.issues.front();
      result.status = MeshResult::Status::Failed;
      result.error = operationError(
          OperationError::Kind::WrongMesh,
          "the mesher made a mesh that is not a conforming triangulation of the domain (" +
              std::to_string(report.totalIssues) + " problems; the first: " + first.message + ")",
          first.point, first.vertices);
      result.error->form.clear();  // the message's ids are the mesh's, with no placeholders
      return result;
    }
  }

  // The Delaunay meshers and the hybrid (whose rounds end on smoothing and Delaunay flips) skip
  // the light cleanup.
  const bool frontMesher = options.algorithm == Algorithm::AdvancingFront ||
                           options.algorithm == Algorithm::DivideAndConquer;
  if (options.cleanup && frontMesher && !result.delaunay) {
    LightCleanupOptions cleanup;
    cleanup.pinned = plan.setup->topology->isolatedVertices;  // the mesh keeps them exactly
    arena.execute([&] { result.cleanupReport = lightCleanup(result.mesh, cleanup, cancel); });
    result.seconds.cleanup = clock.lap();
    // The mesh is whole after a cancelled cleanup, only not as smooth.
    if (cancel.cancelled()) result.status = MeshResult::Status::Cancelled;
  }
  if (options.minAngleGuarantee && !result.delaunay) {
    DelaunayMesher pass(plan.setup->domain, plan.setup->topology, result.mesh, options.delaunay);
    const RunOutcome guarantee = runToEnd(pass, cancel);
    result.delaunay = pass.report();
    result.mesh = pass.mesh();
    result.seconds.guarantee = clock.lap();
    if (guarantee.status == RunOutcome::Status::Cancelled) {
      result.status = MeshResult::Status::Cancelled;
    } else if (guarantee.status == RunOutcome::Status::Failed) {
      result.status = MeshResult::Status::Failed;
      result.error = guarantee.error;
    }
  }
  return result;
}

}  // namespace fm
