#include "core/pipeline/make_mesher.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/delaunay/delaunay_mesher.h"
#include "core/domain/validate.h"
#include "core/front/advancing_front.h"
#include "core/hybrid/hybrid_mesher.h"
#include "core/hybrid/mesh_size_field.h"
#include "core/operation/number_text.h"
#include "core/operation/stopwatch.h"
#include "core/partition/divide_and_conquer.h"
#include "core/sizing/boundary_discretisation.h"
#include "core/sizing/domain_size_field.h"
#include "core/sizing/triangle_estimate.h"

namespace fm {

std::vector<OptionProblem> optionProblems(const MeshOptions& options, bool allParts) {
  std::vector<OptionProblem> problems;
  if (!options.size.automatic && !(options.size.h > 0 && std::isfinite(options.size.h)))
    problems.push_back({"size/h", "the uniform size must be a positive number, not " +
                                      numberText(options.size.h)});
  for (const PointSource& source : options.size.sources)
    if (!(source.size > 0 && std::isfinite(source.size)) || !(source.radius >= 0) ||
        !std::isfinite(source.position.x()) || !std::isfinite(source.position.y())) {
      problems.push_back({"size/sources",
                          "a point source needs a finite position, a positive "
                          "size and a radius of at least 0"});
      break;
    }
  if (const std::string problem = frontOptionsProblem(options.front); !problem.empty())
    problems.push_back({"front", problem});
  if (allParts || options.algorithm == Algorithm::DivideAndConquer) {
    if (const std::string problem = partitionOptionsProblem(options.partition); !problem.empty())
      problems.push_back({"partition", problem});
    if (options.threads < 0)
      problems.push_back({"threads", "the thread count must be 0 (all) or positive, not " +
                                         std::to_string(options.threads)});
  }
  if (allParts || options.algorithm == Algorithm::Hybrid ||
      (options.size.automatic && options.size.hybrid))
    if (const std::string problem = hybridOptionsProblem(options.hybrid); !problem.empty())
      problems.push_back({"hybrid", problem});
  if (allParts || options.algorithm == Algorithm::Ruppert || options.minAngleGuarantee)
    for (const DelaunayOptionProblem& problem : delaunayOptionProblems(options.delaunay))
      problems.push_back({"delaunay/" + problem.field, problem.message});
  return problems;
}

namespace {

// The hybrid run to its end on the domain, its converged sizes as a field; null with `problem`
// set when it fails.
std::shared_ptr<const SizeField> hybridSizeField(const MeshSetup& setup, std::string& problem) {
  HybridMesher hybrid(setup.domain, setup.topology, setup.options.hybrid);
  const RunOutcome outcome = runToEnd(hybrid);
  if (!outcome.ok()) {
    problem = "the hybrid's size field could not be made: " +
              (outcome.error ? outcome.error->message : std::string("interrupted"));
    return nullptr;
  }
  return std::make_shared<const MeshSizeField>(hybrid.mesh(), hybrid.sizes());
}

}  // namespace

MeshPlan planMesh(const Domain& domain, const MeshOptions& options) {
  MeshPlan plan;
  auto start = std::chrono::steady_clock::now();
  plan.issues = validate(domain);
  plan.optionProblems = optionProblems(options);
  if (hasErrors(plan.issues) || !plan.optionProblems.empty()) {
    plan.validateSeconds = secondsSince(start);
    return plan;
  }
  MeshSetup setup;
  setup.domain = std::make_shared<const Domain>(domain);
  setup.topology = std::make_shared<const DomainTopology>(analyseTopology(*setup.domain));
  setup.options = options;
  plan.validateSeconds = secondsSince(start);
  start = std::chrono::steady_clock::now();
  // The front meshers fill the region to the size field, so their boundary should be at that
  // size; the Delaunay meshers keep the input's points (cdt) or split segments themselves.
  const bool frontMesher = options.algorithm == Algorithm::AdvancingFront ||
                           options.algorithm == Algorithm::DivideAndConquer;
  const bool hybridSize = frontMesher && options.size.automatic && options.size.hybrid;
  if (hybridSize) {
    std::string problem;
    setup.size = hybridSizeField(setup, problem);
    if (!setup.size) {
      plan.optionProblems.push_back({"size/hybrid", problem});
      plan.sizingSeconds = secondsSince(start);
      return plan;
    }
  } else {
    setup.size = makeSizeField(*setup.domain, *setup.topology, options.size);
  }
  if (!options.keepBoundary && frontMesher) {
    BoundaryDiscretisation split;
    try {
      split = discretiseBoundary(*setup.domain, *setup.size);
    } catch (const std::invalid_argument& e) {
      plan.optionProblems.push_back(
          {"size/h", std::string("the boundary cannot be split to the size: ") + e.what()});
      plan.sizingSeconds = secondsSince(start);
      return plan;
    }
    if (split.splitSegments > 0) {
      plan.splitSegments = split.splitSegments;
      plan.addedBoundaryVertices = split.addedVertices;
      setup.domain = std::make_shared<const Domain>(std::move(split.domain));
      setup.topology = std::make_shared<const DomainTopology>(analyseTopology(*setup.domain));
      // The field again, from the new boundary: the automatic one follows its spacing (the
      // hybrid's already holds the sizes the boundary was split to).
      if (!hybridSize) setup.size = makeSizeField(*setup.domain, *setup.topology, options.size);
    }
  }
  plan.expectedTriangles =
      estimateTriangles(*setup.size, setup.domain->bounds(), setup.topology->meshedArea);
  // An area bound asks for at least area / bound triangles, whatever the sizes say.
  if (options.algorithm == Algorithm::Ruppert || options.minAngleGuarantee)
    plan.expectedTriangles = std::max(
        plan.expectedTriangles, areaBoundTriangles(*setup.topology, options.delaunay.maxArea));
  plan.sizingSeconds = secondsSince(start);
  plan.setup = std::move(setup);
  return plan;
}

std::unique_ptr<Operation> makeMesher(const MeshSetup& setup) {
  const MeshOptions& options = setup.options;
  switch (options.algorithm) {
    case Algorithm::DivideAndConquer:
      return std::make_unique<DivideAndConquer>(*setup.domain, *setup.topology, setup.size,
                                                options.front, options.partition, options.threads);
    case Algorithm::ConstrainedDelaunay:
      return std::make_unique<DelaunayMesher>(setup.domain, setup.topology,
                                              DelaunayMesher::Mode::Triangulate);
    case Algorithm::Ruppert:
      return std::make_unique<DelaunayMesher>(setup.domain, setup.topology,
                                              DelaunayMesher::Mode::Refine, options.delaunay);
    case Algorithm::Hybrid:
      return std::make_unique<HybridMesher>(setup.domain, setup.topology, options.hybrid);
    case Algorithm::AdvancingFront:
      break;
  }
  return std::make_unique<AdvancingFront>(*setup.domain, *setup.topology, setup.size,
                                          options.front);
}

std::unique_ptr<Operation> makeMesher(const Domain& domain, const MeshOptions& options) {
  MeshPlan plan = planMesh(domain, options);
  if (!plan.optionProblems.empty())
    throw std::invalid_argument(plan.optionProblems.front().message);
  for (const DomainIssue& issue : plan.issues)
    if (issue.severity == DomainIssue::Severity::Error)
      throw std::invalid_argument("the domain is not valid: " + issue.message(domain.idBase));
  return makeMesher(*plan.setup);
}

}  // namespace fm
