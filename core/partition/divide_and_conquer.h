#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/domain/domain.h"
#include "core/domain/domain_topology.h"
#include "core/front/front_options.h"
#include "core/operation/operation.h"
#include "core/partition/partition_options.h"
#include "core/partition/partition_tree.h"
#include "core/sizing/size_field.h"

namespace fm {

// Divide and conquer with empty zones (seed 000, slides 21-35): the cut tree of
// buildPartitionTree; each leaf meshed by the advancing front restricted to its wall, the front
// edges it cannot advance there exposed; each merge restarts the front on the union of its
// children's exposed edges under its own wall; the root, without a wall, closes the mesh. A leaf
// inside the domain with no front starts from one equilateral triangle and grows out.
//
// Siblings run in parallel on oneTBB, a merge after both its children. The result does not depend
// on the number of threads: every node's work depends only on its inputs, and the mesh is
// assembled in event order, so vertex and triangle ids are the same for any thread count.
//
// One PartitionEvent per step (see its comment for the order). mesh() grows at each LeafEnd and
// MergeEnd by the triangles that node made, tagged with its id, and the vertices it added; the
// domain's vertices come first, unchanged, as with the advancing front. Its neighbour table and
// constrained edges are kept up to date at each End: a node's own table comes from its front,
// and the edges between nodes are paired as they meet. The work is done when an
// End event needs it, so that a run can be cancelled between steps: with one thread that node
// alone (at most one node's results are held), with more two sibling subtrees at a time (about
// an eighth of the domain each).
class DivideAndConquer final : public Operation {
 public:
  // threads: at most this many worker threads (tbb::global_control); 0 for oneTBB's default.
  DivideAndConquer(const Domain& domain, const DomainTopology& topology,
                   std::shared_ptr<const SizeField> size, const FrontOptions& front = {},
                   const PartitionOptions& partition = {}, int threads = 0);
  ~DivideAndConquer() override;

  StepEvent step() override;
  bool done() const override { return failed_ || (!pendingError_ && next_ >= plan_.size()); }
  double progress() const override;
  const TriMesh& mesh() const override { return mesh_; }
  std::int64_t stepsPerCheck() const override { return 1; }
  std::int64_t plannedSteps() const override;
  // Cheap: the nodes' computed results are shared with the copy (they never change once made;
  // whichever copy needs a node first computes it for all), only the assembled mesh is copied.
  std::unique_ptr<Operation> clone() const override;
  // Moves the mesh out (after the run); the operation is then spent.
  TriMesh takeMesh() { return std::move(mesh_); }

  const PartitionTree& tree() const { return tree_; }
  // Viewers ask for the cut tree as viewOf<const PartitionTree>.
  void* view(const std::type_info& type) override {
    return type == typeid(PartitionTree) ? &tree_ : nullptr;
  }
  bool failed() const { return failed_; }
  int eventCount() const { return static_cast<int>(plan_.size()); }
  int fallbackSteps() const { return fallbackSteps_; }     // the root's constrained-Delaunay steps
  std::int64_t frontSteps() const { return frontSteps_; }  // triangles the fronts made so far
  // The bytes the nodes' results hold besides the mesh: a node's triangles go once it has
  // joined the mesh, its exposed edges once its parent has; its points stay until the end.
  std::size_t heldBytes() const;

 private:
  // A vertex before final numbering: a domain vertex, or the i-th vertex a node added.
  using VertexKey = std::uint64_t;
  struct NodeResult;
  struct PlannedEvent {
    PartitionEvent::Kind kind;
    int node;
  };

  DivideAndConquer(const DivideAndConquer& other);

  VertexKey keyOf(int node, int index) const;
  Vec2 position(VertexKey key) const;
  int globalId(VertexKey key) const;
  void ensureComputed(int node);
  void computeBatch(int node);
  void startNextBatch();
  void computeSubtree(int node);
  void compute(int node);
  PartitionEvent describe(const PlannedEvent& planned) const;
  StepEvent finish(int node, PartitionEvent event);
  // Pairs a node's open edges (its triangles from firstTriangle on) with the open edges so far.
  void stitch(int firstTriangle, const std::vector<std::pair<int, int>>& open);

  std::vector<Vec2> domainPoints_;
  std::shared_ptr<const SizeField> size_;
  std::shared_ptr<const SizeField> indexSize_;  // sizes the nodes' front indexes (see compute)
  FrontOptions frontOptions_;
  int threads_ = 0;
  PartitionTree tree_;
  std::vector<int> unitRoot_;  // per node: the subtree computed with it
  // With more than one thread, the next batch of subtrees is computed while the events of the
  // last one add its triangles to the mesh. A copy starts with no such work (clone waits for it).
  class Ahead;
  class AheadSlot {
   public:
    AheadSlot();
    AheadSlot(const AheadSlot&);
    AheadSlot& operator=(const AheadSlot&) = delete;
    ~AheadSlot();
    Ahead& operator*() const { return *ahead_; }

   private:
    std::unique_ptr<Ahead> ahead_;
  };
  mutable AheadSlot ahead_;
  // Shared with clones; a finished node's working data is dropped only when no clone holds it.
  std::vector<std::shared_ptr<NodeResult>> results_;
  std::vector<int> pointOffsets_;  // per node: its first added vertex in mesh_, once finished
  std::vector<PlannedEvent> plan_;
  size_t next_ = 0;
  TriMesh mesh_;
  // Triangle edges of the mesh so far with nothing across yet, by directed edge (from << 32 |
  // to): their twins come with a later node, or they are the domain boundary.
  std::unordered_map<std::uint64_t, std::pair<int, int>> openEdges_;  // (triangle, edge)
  std::vector<std::uint64_t> segmentKeys_;  // sorted undirected keys of mesh_.segments
  int domainVertices_ = 0;
  bool failed_ = false;
  std::optional<OperationError> pendingError_;
  int fallbackSteps_ = 0;
  std::int64_t frontSteps_ = 0;
};

}  // namespace fm
