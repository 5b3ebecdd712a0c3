#include "core/pipeline/mesh_pipeline.h"

#include <chrono>
#include <cmath>
#include <string>

#include "core/domain/domain_topology.h"
#include "core/domain/validate.h"
#include "core/front/advancing_front.h"
#include "core/improve/light_cleanup.h"
#include "core/partition/divide_and_conquer.h"
#include "core/sizing/domain_size_field.h"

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
  MeshResult result;
  Stopwatch clock;
  result.issues = validate(domain);
  if (hasErrors(result.issues)) {
    result.status = MeshResult::Status::InvalidDomain;
    result.seconds.validate = clock.lap();
    return result;
  }
  const DomainTopology topology = analyseTopology(domain);
  result.seconds.validate = clock.lap();

  if (!options.size.automatic && !(options.size.h > 0 && std::isfinite(options.size.h))) {
    result.status = MeshResult::Status::Failed;
    result.error = OperationError{
        "the uniform size must be a positive number, not " + std::to_string(options.size.h),
        Vec2(0, 0),
        {}};
    return result;
  }
  if (const std::string problem = frontOptionsProblem(options.front); !problem.empty()) {
    result.status = MeshResult::Status::Failed;
    result.error = OperationError{"invalid front options: " + problem, Vec2(0, 0), {}};
    return result;
  }
  if (options.algorithm == Algorithm::DivideAndConquer) {
    if (const std::string problem = partitionOptionsProblem(options.partition); !problem.empty()) {
      result.status = MeshResult::Status::Failed;
      result.error = OperationError{"invalid partition options: " + problem, Vec2(0, 0), {}};
      return result;
    }
    if (options.threads < 0) {
      result.status = MeshResult::Status::Failed;
      result.error = OperationError{
          "the thread count must be 0 (all) or positive, not " + std::to_string(options.threads),
          Vec2(0, 0),
          {}};
      return result;
    }
  }
  const std::shared_ptr<const SizeField> size = makeSizeField(domain, topology, options.size);
  result.seconds.sizing = clock.lap();

  RunOutcome outcome;
  if (options.algorithm == Algorithm::DivideAndConquer) {
    DivideAndConquer mesher(domain, topology, size, options.front, options.partition,
                            options.threads);
    outcome = runToEnd(mesher, cancel, progress, observer);
    result.steps = mesher.frontSteps();
    result.fallbackSteps = mesher.fallbackSteps();
    result.partition = mesher.tree();
    result.mesh = mesher.takeMesh();
  } else {
    AdvancingFront mesher(domain, topology, size, options.front);
    mesher.setRecording(static_cast<bool>(observer));
    outcome = runToEnd(mesher, cancel, progress, observer);
    result.steps = outcome.steps;
    result.fallbackSteps = mesher.fallbackSteps();
    result.mesh = mesher.takeMesh();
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

  if (options.cleanup) {
    result.cleanupReport = lightCleanup(result.mesh);
    result.seconds.cleanup = clock.lap();
  }
  return result;
}

}  // namespace fm
