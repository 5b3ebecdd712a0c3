#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/delaunay/delaunay_mesher.h"
#include "core/domain/domain.h"
#include "core/domain/domain_issue.h"
#include "core/hybrid/hybrid_mesher.h"
#include "core/improve/improve_report.h"
#include "core/mesh/tri_mesh.h"
#include "core/operation/operation.h"
#include "core/partition/partition_tree.h"
#include "core/pipeline/make_mesher.h"
#include "core/pipeline/mesh_options.h"

namespace fm {

// Seconds spent in each phase of meshDomain.
struct PhaseTimes {
  double validate = 0.0;
  double sizing = 0.0;
  double mesh = 0.0;
  double cleanup = 0.0;
  double verify = 0.0;
  double guarantee = 0.0;  // af and dc with the minimum-angle guarantee
};

struct MeshResult {
  enum class Status { Ok, InvalidDomain, Failed, Cancelled };
  Status status = Status::Ok;
  TriMesh mesh;
  std::vector<DomainIssue> issues;      // validation findings (errors make InvalidDomain)
  std::optional<OperationError> error;  // set when Failed
  PhaseTimes seconds;
  std::int64_t steps = 0;  // triangles the advancing front made (all fronts, divide and conquer)
  int fallbackSteps = 0;   // steps the advancing front's constrained-Delaunay fallback decided
  int splitSegments = 0;   // input segments split to the local size before meshing
  int addedBoundaryVertices = 0;  // mesh vertices those splits added after the domain's own
  // The domain meshed: the input with its long segments split (MeshSetup::domain); set once the
  // plan succeeded. Its segments are the mesh's boundary edges.
  std::shared_ptr<const Domain> meshedDomain;
  std::optional<ImproveReport> cleanupReport;  // set when the light cleanup ran
  std::optional<PartitionTree> partition;      // divide and conquer: the cut tree (triangle tags)
  // cdt, ruppert, and the guarantee pass of af and dc: counts, what is left below the bound
  std::optional<DelaunayReport> delaunay;
  std::optional<HybridReport> hybrid;  // hybrid: rounds, centroids, flips, convergence
  bool ok() const { return status == Status::Ok; }
};

// The end-to-end path the CLI and the editor share: validate, build the size field, mesh with the
// chosen algorithm, run the light cleanup if asked (af and dc only: it would undo what cdt and
// ruppert guarantee). Never throws for a bad domain. An observer
// receives every mesher step with its full record (the trace writer); without one, batch runs
// do not build records. A failed run keeps the partial mesh.
MeshResult meshDomain(const Domain& domain, const MeshOptions& options,
                      const CancelToken& cancel = {}, const ProgressSink& progress = {},
                      const StepObserver& observer = {});

// The same from a plan made by planMesh, for a caller that needs the setup (the domain meshed,
// with its split segments) before the steps come, as a trace writer does.
MeshResult meshDomain(MeshPlan plan, const CancelToken& cancel = {},
                      const ProgressSink& progress = {}, const StepObserver& observer = {});

}  // namespace fm
