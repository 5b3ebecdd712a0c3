#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/domain/domain.h"
#include "core/domain/domain_issue.h"
#include "core/domain/domain_topology.h"
#include "core/operation/operation.h"
#include "core/pipeline/mesh_options.h"
#include "core/sizing/size_field.h"

// The one way from a domain and options to a mesher, for meshDomain, the editor's Mesher dock and
// its stepper: validate the domain and the options once, build the topology and the size field
// once, then make as many meshers from them as a timeline needs.
namespace fm {

// One thing wrong with the meshing options: where (the option's path in a project file's
// "options") and why, in one sentence with the value found.
struct OptionProblem {
  std::string option;   // "size/h", "front", "partition", "threads"
  std::string message;  // "the uniform size must be a positive number, not 0"
};

// Every problem of the options, one each; empty when they are fine. Options that the chosen
// algorithm does not use are checked too when `allParts` (a project file holds them all).
std::vector<OptionProblem> optionProblems(const MeshOptions& options, bool allParts = false);

// What every mesher of one domain starts from: the domain, its topology and its size field,
// shared by the meshers (and snapshots) made from it. The domain is the one meshed: the input with
// its long segments split (unless options.keepBoundary), so its vertices 0..n-1 are the input's
// and the vertices after them lie on the input's segments.
struct MeshSetup {
  std::shared_ptr<const Domain> domain;
  std::shared_ptr<const DomainTopology> topology;
  std::shared_ptr<const SizeField> size;
  MeshOptions options;
};

// The domain validated, the options checked, and when both are fine, the setup built.
struct MeshPlan {
  std::vector<DomainIssue> issues;            // validation findings; errors leave setup empty
  std::vector<OptionProblem> optionProblems;  // any leaves setup empty
  std::optional<MeshSetup> setup;
  int splitSegments = 0;           // input segments split to the local size
  int addedBoundaryVertices = 0;   // the vertices those splits appended
  double validateSeconds = 0.0;    // validation and topology
  double sizingSeconds = 0.0;      // the size field and the boundary's discretisation
  double expectedTriangles = 0.0;  // estimateTriangles over the meshed region, once set up
  bool ok() const { return setup.has_value(); }
};

MeshPlan planMesh(const Domain& domain, const MeshOptions& options);

// The mesher the setup's options choose, ready to step. Steps are deterministic, so two meshers
// made from one setup take the same steps.
std::unique_ptr<Operation> makeMesher(const MeshSetup& setup);

// planMesh then makeMesher; throws std::invalid_argument with the first error when the domain or
// the options are not valid.
std::unique_ptr<Operation> makeMesher(const Domain& domain, const MeshOptions& options);

}  // namespace fm
