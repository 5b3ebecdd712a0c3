#include "core/partition/divide_and_conquer.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <future>
#include <numbers>
#include <numeric>
#include <string>

#include "core/front/advancing_front.h"
#include "core/front/bucket_grid.h"
#include "core/mesh/edge_key.h"
#include "core/mesh/huge_pages.h"
#include "core/partition/fork_join.h"
#include "core/sizing/raster_min_size_field.h"

namespace fm {

namespace {

// The subtrees computed in one step (two siblings) hold about this share of the domain's expected
// triangles each: big enough that the threads stay busy, small enough to cancel a long run
// between steps.
constexpr double kUnitShare = 1.0 / 8.0;
// A merge meshes a strip along its cut, its children's empty zones and a few layers of triangles
// beside them; its index covers that strip (what lies beyond goes to the border cells).
constexpr double kMergeStripLayers = 4.0;
// A walled node exposes an edge rather than make a worse triangle: near its walls the only valid
// apexes are often poor, and its parent, with the room beyond the wall, does better.
constexpr double kWalledMinQuality = 0.5;

// An error vertex the node's front did not have.
constexpr std::uint64_t kNoVertex = ~std::uint64_t{0};

// The mesh's assembly renumbers a node's triangles in blocks of this many per task.
constexpr size_t kAssemblyGrain = 8192;

// At most `threads` worker threads while it lives (0: oneTBB's default).
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads) {
    if (threads > 0)
      control_.emplace(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
  }

 private:
  std::optional<tbb::global_control> control_;
};

// Frees a vector's memory: `v = {}` would only clear it (it assigns an empty initializer list).
template <class T>
void release(std::vector<T>& v) {
  std::vector<T>().swap(v);
}

BBox mergeStrip(const PartitionNode& node, const SizeField& size) {
  BBox strip = node.box;
  const int axis = node.axis;
  const double half = node.zoneWidth + kMergeStripLayers * size.maxSize();
  strip.min[axis] = std::max(strip.min[axis], node.cut - half);
  strip.max[axis] = std::min(strip.max[axis], node.cut + half);
  return strip;
}

}  // namespace

struct DivideAndConquer::NodeResult {
  // Claimed by the first run to compute it: this one, its work ahead, or a clone's (they share
  // the results), which may be on other threads; the others wait for `ready`.
  std::atomic<bool> claimed{false};
  // Its results are complete: loaded (acquire) before reading them on another thread.
  std::atomic<bool> ready{false};
  std::optional<OperationError> error;
  std::vector<VertexKey> errorVertices;
  std::vector<VertexKey> inputs;  // its local vertices 0 .. k-1, sorted
  // Its front's points: the inputs' positions, then from firstAdded on its own vertices (a seed
  // triangle's first), kept whole rather than copied out.
  std::vector<Vec2> points;
  size_t firstAdded = 0;
  // Its triangles in local vertex ids: the seed triangle (if any), then the front's, so the
  // front's triangle i is the node's i + seeds.
  std::optional<Triangle> seed;
  std::vector<Triangle> triangles;             // the front's
  std::vector<std::array<int, 3>> neighbours;  // the front's, in the front's triangle ids or -1
  std::vector<std::uint8_t> constrained;       // per node triangle: its edges on domain segments
  // The node's triangle edges with nothing across inside the node, (triangle, edge): their twins
  // come with another node, or they are the domain boundary.
  std::vector<std::pair<int, int>> open;
  std::vector<std::pair<VertexKey, VertexKey>> start;    // the front it started from
  std::vector<std::pair<VertexKey, VertexKey>> exposed;  // handed to its parent
  std::vector<VertexKey> freeLeft;  // isolated vertices it did not reach, handed to its parent
  std::int64_t steps = 0;
  int fallbackSteps = 0;

  void markReady() {
    ready.store(true, std::memory_order_release);
    ready.notify_all();
  }
  // Returns once whichever run claimed it has finished it.
  void awaitReady() const { ready.wait(false, std::memory_order_acquire); }
};

DivideAndConquer::DivideAndConquer(const Domain& domain, const DomainTopology& topology,
                                   std::shared_ptr<const SizeField> size, const FrontOptions& front,
                                   const PartitionOptions& partition, int threads)
    : size_(std::move(size)), frontOptions_(front), threads_(threads) {
  domainPoints_.reserve(domain.vertices.size());
  for (const DomainVertex& v : domain.vertices) domainPoints_.push_back(v.position);
  mesh_.points = domainPoints_;
  std::vector<bool> bordersRegion(domain.segments.size(), false);
  for (const DomainTopology::BoundaryEdge& be : topology.boundaryEdges)
    if (be.segment >= 0 && be.segment < static_cast<int>(bordersRegion.size()))
      bordersRegion[static_cast<size_t>(be.segment)] = true;
  for (size_t s = 0; s < domain.segments.size(); ++s)
    if (bordersRegion[s]) mesh_.segments.push_back(domain.segments[s]);
  domainVertices_ = static_cast<int>(domain.vertices.size());
  for (const Segment& seg : mesh_.segments) segmentKeys_.push_back(undirectedEdgeKey(seg.a, seg.b));
  std::sort(segmentKeys_.begin(), segmentKeys_.end());

  if (const std::string problem = partitionOptionsProblem(partition); !problem.empty()) {
    pendingError_ = operationError(OperationError::Kind::InvalidOptions,
                                   "invalid partition options: " + problem, Vec2(0, 0));
    return;
  }
  if (threads < 0) {
    pendingError_ = operationError(
        OperationError::Kind::InvalidOptions,
        "the thread count must be 0 (all) or positive, not " + std::to_string(threads), Vec2(0, 0));
    return;
  }
  tree_ = buildPartitionTree(domain, topology, *size_, partition);
  const int n = tree_.size();
  // Every node builds a front index over its box, asking minSize once per index cell where the
  // size varies enough to split cells: through a raster made once, that costs a few look-ups,
  // not a descent of the size field each (the boxes of all the levels together cover the domain
  // once per level). One node, or a field too even to split any cell, needs no raster.
  const bool graded = size_->maxSize() > BucketGrid::kSplitRatio * size_->minSize(tree_.root().box);
  indexSize_ = n > 1 && graded
                   ? std::make_shared<RasterMinSizeField>(size_, tree_.root().box, size_->maxSize())
                   : size_;
  if (tree_.expectedTriangles > 0 && tree_.expectedTriangles < 1e9) {
    // The arrays grow once, not by doubling at every node's end.
    const auto triangles = static_cast<size_t>(1.05 * tree_.expectedTriangles);
    mesh_.triangles.reserve(triangles);
    mesh_.tags.reserve(triangles);
    mesh_.neighbours.reserve(triangles);
    mesh_.constrainedEdges.reserve(triangles);
    mesh_.points.reserve(mesh_.points.size() + triangles / 2);
    adviseHugePages(mesh_.triangles);
    adviseHugePages(mesh_.tags);
    adviseHugePages(mesh_.neighbours);
    adviseHugePages(mesh_.constrainedEdges);
    adviseHugePages(mesh_.points);
  }
  results_.reserve(static_cast<size_t>(n));
  for (int id = 1; id <= n; ++id) results_.push_back(std::make_shared<NodeResult>());
  pointOffsets_.assign(static_cast<size_t>(n), -1);

  // Parents come before children (breadth-first ids).
  const double unitLimit = std::max(kUnitShare * tree_.expectedTriangles, partition.leafTriangles);
  unitRoot_.assign(static_cast<size_t>(n), 0);
  for (int id = 1; id <= n; ++id) {
    const int parent = tree_.node(id).parent;
    const int inherited = parent > 0 ? unitRoot_[static_cast<size_t>(parent - 1)] : 0;
    unitRoot_[static_cast<size_t>(id - 1)] =
        inherited > 0 && tree_.node(inherited).expectedTriangles <= unitLimit ? inherited : id;
  }

  using Kind = PartitionEvent::Kind;
  for (int id = 1; id <= n; ++id)
    if (!tree_.node(id).leaf()) plan_.push_back({Kind::Cut, id});
  const std::vector<int> leaves = tree_.leavesInOrder();
  for (int id : leaves) {
    plan_.push_back({Kind::LeafStart, id});
    plan_.push_back({Kind::LeafEnd, id});
  }
  // Merges from the lowest up; among equals, in depth-first order.
  std::vector<int> order(static_cast<size_t>(n), 0), stack{1};
  for (int rank = 0; !stack.empty(); ++rank) {
    const int id = stack.back();
    stack.pop_back();
    order[static_cast<size_t>(id - 1)] = rank;
    const PartitionNode& node = tree_.node(id);
    if (!node.leaf()) {
      stack.push_back(node.children[1]);
      stack.push_back(node.children[0]);
    }
  }
  std::vector<int> merges;
  for (int id = 1; id <= n; ++id)
    if (!tree_.node(id).leaf()) merges.push_back(id);
  std::sort(merges.begin(), merges.end(), [&](int a, int b) {
    const int ha = tree_.node(a).height, hb = tree_.node(b).height;
    return ha != hb ? ha < hb
                    : order[static_cast<size_t>(a - 1)] < order[static_cast<size_t>(b - 1)];
  });
  for (int id : merges) {
    plan_.push_back({Kind::MergeStart, id});
    plan_.push_back({Kind::MergeEnd, id});
  }
}

// The work ahead runs on a thread of its own (std::async), which starts oneTBB's parallel work
// itself: its start and its end are then seen by ThreadSanitizer, as a task group's are not.
class DivideAndConquer::Ahead {
 public:
  ~Ahead() { wait(); }
  template <class Work>
  void run(int threads, Work work) {
    limit_.emplace(threads);
    pending_ = std::async(std::launch::async, std::move(work));
  }
  void wait() {
    if (!pending_.valid()) return;
    pending_.get();
    limit_.reset();
  }

 private:
  std::future<void> pending_;
  std::optional<ThreadLimit> limit_;  // as long as the work runs
};

DivideAndConquer::AheadSlot::AheadSlot() : ahead_(std::make_unique<Ahead>()) {}
DivideAndConquer::AheadSlot::AheadSlot(const AheadSlot&) : ahead_(std::make_unique<Ahead>()) {}
DivideAndConquer::AheadSlot::~AheadSlot() = default;

DivideAndConquer::~DivideAndConquer() {
  (*ahead_).wait();  // it works on the members
}

DivideAndConquer::DivideAndConquer(const DivideAndConquer& other) = default;

std::unique_ptr<Operation> DivideAndConquer::clone() const {
  (*ahead_).wait();  // the copy shares the node results: they must be complete
  return std::unique_ptr<Operation>(new DivideAndConquer(*this));
}

DivideAndConquer::VertexKey DivideAndConquer::keyOf(int node, int index) const {
  return (static_cast<VertexKey>(node) << 32) | static_cast<std::uint32_t>(index);
}

Vec2 DivideAndConquer::position(VertexKey key) const {
  const auto node = static_cast<size_t>(key >> 32);
  const auto index = static_cast<size_t>(key & 0xffffffffu);
  if (node == 0) return domainPoints_[index];
  const NodeResult& r = *results_[node - 1];
  return r.points[r.firstAdded + index];
}

int DivideAndConquer::globalId(VertexKey key) const {
  const auto node = static_cast<size_t>(key >> 32);
  const int index = static_cast<int>(key & 0xffffffffu);
  return node == 0 ? index : pointOffsets_[node - 1] + index;
}

std::size_t DivideAndConquer::heldBytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  (*ahead_).wait();  // its work writes the results
  std::size_t total = 0;
  for (const std::shared_ptr<NodeResult>& r : results_)
    // A node a clone's run is computing now is left out.
    if (!r->claimed.load(std::memory_order_acquire) || r->ready.load(std::memory_order_acquire))
      total += bytes(r->errorVertices) + bytes(r->inputs) + bytes(r->points) + bytes(r->triangles) +
               bytes(r->neighbours) + bytes(r->constrained) + bytes(r->open) + bytes(r->start) +
               bytes(r->exposed) + bytes(r->freeLeft);
  return total;
}

std::int64_t DivideAndConquer::plannedSteps() const {
  // A refused option ends the run at its first step, with the error.
  return pendingError_ || failed_ ? -1 : static_cast<std::int64_t>(plan_.size());
}

double DivideAndConquer::progress() const {
  if (done()) return 1.0;
  if (!(tree_.expectedTriangles > 0)) return 0.0;
  return std::clamp(mesh_.numTriangles() / tree_.expectedTriangles, 0.0, 0.99);
}

void DivideAndConquer::ensureComputed(int node) {
  NodeResult& r = *results_[static_cast<size_t>(node - 1)];
  if (r.ready.load(std::memory_order_acquire)) return;
  (*ahead_).wait();
  if (!r.claimed.load(std::memory_order_acquire)) {
    const ThreadLimit limit(threads_);
    // One thread computes each node at its End: its results are then still in cache when they
    // join the mesh, and at most one node's are held. More threads compute subtrees together.
    if (threads_ == 1)
      computeSubtree(node);
    else
      computeBatch(node);
  }
  r.awaitReady();  // computed here, by the work ahead, or by a clone's run
  if (threads_ != 1) startNextBatch();
}

void DivideAndConquer::startNextBatch() {
  for (size_t e = next_; e < plan_.size(); ++e) {
    const PlannedEvent& planned = plan_[e];
    if (planned.kind != PartitionEvent::Kind::LeafEnd &&
        planned.kind != PartitionEvent::Kind::MergeEnd)
      continue;
    if (results_[static_cast<size_t>(planned.node - 1)]->claimed.load(std::memory_order_acquire))
      continue;
    const int node = planned.node;
    (*ahead_).run(threads_, [this, node] { computeBatch(node); });
    return;
  }
}

void DivideAndConquer::computeBatch(int node) {
  const int unit = unitRoot_[static_cast<size_t>(node - 1)];
  // A sibling subtree of the same kind goes along: while one of the two merges its top (one
  // thread's work), the other keeps the other thread busy.
  const int parent = tree_.node(unit).parent;
  if (parent > 0) {
    const std::array<int, 2>& children = tree_.node(parent).children;
    const int sibling = children[0] == unit ? children[1] : children[0];
    if (unitRoot_[static_cast<size_t>(sibling - 1)] == sibling &&
        !results_[static_cast<size_t>(sibling - 1)]->claimed.load(std::memory_order_acquire)) {
      parallelInvoke([&] { computeSubtree(unit); }, [&] { computeSubtree(sibling); });
      return;
    }
  }
  computeSubtree(unit);
}

void DivideAndConquer::computeSubtree(int node) {
  NodeResult& r = *results_[static_cast<size_t>(node - 1)];
  if (r.claimed.load(std::memory_order_acquire)) {
    r.awaitReady();
    return;
  }
  const PartitionNode& n = tree_.node(node);
  if (!n.leaf())
    parallelInvoke([&] { computeSubtree(n.children[0]); }, [&] { computeSubtree(n.children[1]); });
  compute(node);
}

void DivideAndConquer::compute(int id) {
  const PartitionNode& node = tree_.node(id);
  NodeResult& r = *results_[static_cast<size_t>(id - 1)];
  if (r.claimed.exchange(true, std::memory_order_acq_rel)) {  // another run was first
    r.awaitReady();
    return;
  }
  std::vector<VertexKey> free;
  if (!node.leaf())
    for (int c : node.children) {
      NodeResult& child = *results_[static_cast<size_t>(c - 1)];
      child.awaitReady();  // computed by this run or another one; its writes are seen from here
      if (child.error) {   // reported at the child's end; nothing to merge
        r.error = child.error;
        r.markReady();
        return;
      }
      r.start.insert(r.start.end(), child.exposed.begin(), child.exposed.end());
      free.insert(free.end(), child.freeLeft.begin(), child.freeLeft.end());
    }
  for (const auto& [a, b] : node.edges)
    r.start.emplace_back(static_cast<VertexKey>(a), static_cast<VertexKey>(b));
  for (int v : node.freeVertices) free.push_back(static_cast<VertexKey>(v));

  // Local ids: the keys in order, then what the front adds.
  std::vector<VertexKey>& inputs = r.inputs;
  for (const auto& [a, b] : r.start) inputs.insert(inputs.end(), {a, b});
  for (const auto& [a, b] : node.obstacles)
    inputs.insert(inputs.end(), {static_cast<VertexKey>(a), static_cast<VertexKey>(b)});
  inputs.insert(inputs.end(), free.begin(), free.end());
  std::sort(inputs.begin(), inputs.end());
  inputs.erase(std::unique(inputs.begin(), inputs.end()), inputs.end());
  auto local = [&inputs](VertexKey key) {
    return static_cast<int>(std::lower_bound(inputs.begin(), inputs.end(), key) - inputs.begin());
  };
  const int k = static_cast<int>(inputs.size());
  std::vector<Vec2> points;
  points.reserve(inputs.size() + 3);
  for (VertexKey key : inputs) points.push_back(position(key));
  std::vector<AdvancingFront::SeedEdge> seeds;
  seeds.reserve(r.start.size() + 3);
  for (const auto& [a, b] : r.start) seeds.push_back({{local(a), local(b)}, id});
  std::vector<int> freeLocal;
  for (VertexKey v : free) freeLocal.push_back(local(v));

  if (node.seeded) {
    // An equilateral triangle at the wall's centre; its sides, reversed, are the front.
    const Vec2 centre = node.wall.center();
    const double radius = size_->size(centre) / std::sqrt(3.0);
    for (int i = 0; i < 3; ++i) {
      const double angle = std::numbers::pi / 2 + 2 * std::numbers::pi * i / 3;
      points.push_back(centre + radius * Vec2(std::cos(angle), std::sin(angle)));
    }
    r.seed = Triangle{k, k + 1, k + 2};
    seeds.push_back({{k, k + 2}, id});
    seeds.push_back({{k + 2, k + 1}, id});
    seeds.push_back({{k + 1, k}, id});
  }

  std::optional<AdvancingFront::Wall> wall;
  if (node.walled) {
    AdvancingFront::Wall w{node.box, node.zone, {}, kWalledMinQuality};
    for (const auto& [a, b] : node.obstacles)
      w.obstacles.emplace_back(local(static_cast<VertexKey>(a)), local(static_cast<VertexKey>(b)));
    wall = std::move(w);
  }
  AdvancingFront af(
      std::move(points), seeds, freeLocal, {}, size_, frontOptions_,
      std::make_unique<BucketGrid>(node.leaf() ? node.box : mergeStrip(node, *size_), *indexSize_),
      std::move(wall));
  // A leaf meshes about its box's expected count (a merge only a strip of its box).
  if (node.leaf() && node.expectedTriangles > 0 && node.expectedTriangles < 1e9)
    af.reserve(static_cast<size_t>(1.05 * node.expectedTriangles));
  const RunOutcome outcome = runToEnd(af);
  r.steps = af.stepsTaken();
  r.fallbackSteps = af.fallbackSteps();
  auto keyOfLocal = [&](int v) {
    return v < k ? inputs[static_cast<size_t>(v)] : keyOf(id, v - k);
  };
  if (!outcome.ok()) {
    r.error = outcome.error;
    if (r.error)
      for (int v : r.error->vertices)
        r.errorVertices.push_back(v >= 0 && v < af.mesh().numPoints() ? keyOfLocal(v) : kNoVertex);
  }
  for (const auto& [a, b] : af.exposedEdges()) r.exposed.emplace_back(keyOfLocal(a), keyOfLocal(b));
  for (int v : af.freeVertices()) r.freeLeft.push_back(keyOfLocal(v));
  TriMesh made = af.takeMesh();
  r.points = std::move(made.points);
  r.firstAdded = static_cast<size_t>(k);
  r.triangles = std::move(made.triangles);
  r.neighbours = std::move(made.neighbours);

  // What the mesh's assembly needs besides a renumbering, found here, in parallel: the edges on
  // domain segments (both ends domain vertices) and the edges to pair with other nodes.
  const int seeded = r.seed ? 1 : 0;
  const int count = seeded + static_cast<int>(r.triangles.size());
  r.constrained.assign(static_cast<size_t>(count), 0);
  auto isDomain = [&](int v) { return v < k && (inputs[static_cast<size_t>(v)] >> 32) == 0; };
  auto scan = [&](int t, const Triangle& tri, const std::array<int, 3>& across) {
    for (int i = 0; i < 3; ++i)
      if (across[static_cast<size_t>(i)] < 0) r.open.emplace_back(t, i);
    // An edge on a domain segment joins two domain vertices, which are inputs (below k): most
    // triangles have at most one input corner.
    if ((tri[0] < k) + (tri[1] < k) + (tri[2] < k) < 2) return;
    for (int i = 0; i < 3; ++i) {
      // Edge i is opposite corner i, as in TriMesh::buildAdjacency.
      const int a = tri[static_cast<size_t>((i + 1) % 3)],
                b = tri[static_cast<size_t>((i + 2) % 3)];
      if (isDomain(a) && isDomain(b) &&
          std::binary_search(segmentKeys_.begin(), segmentKeys_.end(),
                             undirectedEdgeKey(static_cast<int>(inputs[static_cast<size_t>(a)]),
                                               static_cast<int>(inputs[static_cast<size_t>(b)]))))
        r.constrained[static_cast<size_t>(t)] |= static_cast<std::uint8_t>(1u << i);
    }
  };
  if (r.seed) scan(0, *r.seed, {-1, -1, -1});
  for (size_t t = 0; t < r.triangles.size(); ++t)
    scan(static_cast<int>(t) + seeded, r.triangles[t], r.neighbours[t]);
  r.markReady();
}

PartitionEvent DivideAndConquer::describe(const PlannedEvent& planned) const {
  const PartitionNode& node = tree_.node(planned.node);
  PartitionEvent event;
  event.kind = planned.kind;
  event.node = node.id;
  event.parent = node.parent;
  event.depth = node.depth;
  event.box = node.box;
  event.wall = node.wall;
  event.seeded = node.seeded;
  if (planned.kind == PartitionEvent::Kind::Cut) {
    event.axis = node.axis;
    event.position = node.cut;
    event.zoneWidth = node.zoneWidth;
  }
  return event;
}

StepEvent DivideAndConquer::step() {
  if (pendingError_) {
    failed_ = true;
    OperationError error = std::move(*pendingError_);
    pendingError_.reset();
    return error;
  }
  if (done()) return std::monostate{};
  const PlannedEvent planned = plan_[next_++];
  PartitionEvent event = describe(planned);
  const PartitionNode& node = tree_.node(planned.node);
  switch (planned.kind) {
    case PartitionEvent::Kind::Cut:
      break;
    case PartitionEvent::Kind::LeafStart:
      event.front = node.edges;
      break;
    case PartitionEvent::Kind::MergeStart: {
      ensureComputed(node.id);
      for (const auto& [a, b] : results_[static_cast<size_t>(node.id - 1)]->start)
        event.front.emplace_back(globalId(a), globalId(b));
      break;
    }
    case PartitionEvent::Kind::LeafEnd:
    case PartitionEvent::Kind::MergeEnd:
      ensureComputed(node.id);
      return finish(node.id, std::move(event));
  }
  return event;
}

StepEvent DivideAndConquer::finish(int id, PartitionEvent event) {
  const std::shared_ptr<NodeResult>& result = results_[static_cast<size_t>(id - 1)];
  NodeResult& r = *result;
  // Its vertices and triangles join the mesh even when it failed: a failed run keeps the part made.
  const int pointOffset = mesh_.numPoints();
  pointOffsets_[static_cast<size_t>(id - 1)] = pointOffset;
  mesh_.points.insert(mesh_.points.end(),
                      r.points.begin() + static_cast<std::ptrdiff_t>(r.firstAdded), r.points.end());
  const int k = static_cast<int>(r.inputs.size());
  std::vector<int> inputIds(static_cast<size_t>(k));
  for (int v = 0; v < k; ++v)
    inputIds[static_cast<size_t>(v)] = globalId(r.inputs[static_cast<size_t>(v)]);
  const int added = pointOffset - k;  // a local id v >= k is the mesh's vertex v + added
  auto global = [&](const Triangle& t) {
    Triangle out;
    for (size_t c = 0; c < 3; ++c)
      out[c] = t[c] < k ? inputIds[static_cast<size_t>(t[c])] : t[c] + added;
    return out;
  };
  const int first = mesh_.numTriangles();
  const int seeds = r.seed ? 1 : 0;
  const int made = seeds + static_cast<int>(r.triangles.size());
  const auto total = static_cast<size_t>(first + made);
  mesh_.triangles.resize(total);
  mesh_.tags.resize(total, id);
  mesh_.neighbours.resize(total);
  mesh_.constrainedEdges.resize(total);
  if (r.seed) {
    mesh_.triangles[static_cast<size_t>(first)] = global(*r.seed);
    mesh_.neighbours[static_cast<size_t>(first)] = {-1, -1, -1};
  }
  // The renumbering is a pass over every triangle of the mesh: on big nodes the threads share it.
  const int shift = first + seeds;
  auto renumber = [&](size_t begin, size_t end) {
    for (size_t t = begin; t < end; ++t) {
      const size_t to = t + static_cast<size_t>(shift);
      mesh_.triangles[to] = global(r.triangles[t]);
      const std::array<int, 3>& across = r.neighbours[t];
      mesh_.neighbours[to] = {across[0] < 0 ? -1 : across[0] + shift,
                              across[1] < 0 ? -1 : across[1] + shift,
                              across[2] < 0 ? -1 : across[2] + shift};
    }
  };
  {
    const ThreadLimit limit(threads_);
    parallelForRange(0, r.triangles.size(), kAssemblyGrain, renumber);
  }
  std::copy(r.constrained.begin(), r.constrained.end(), mesh_.constrainedEdges.begin() + first);
  stitch(first, r.open);
  event.trianglesMade = made;
  event.triangleIds.resize(static_cast<size_t>(made));
  std::iota(event.triangleIds.begin(), event.triangleIds.end(), first);
  for (const auto& [a, b] : r.exposed) event.front.emplace_back(globalId(a), globalId(b));
  frontSteps_ += r.steps;
  fallbackSteps_ += r.fallbackSteps;
  // What only this event and the parent's start needed, unless a clone still has it to come.
  if (result.use_count() == 1) {
    r.seed.reset();
    release(r.triangles);
    release(r.neighbours);
    release(r.constrained);
    release(r.open);
    release(r.inputs);
    release(r.start);
  }
  if (!tree_.node(id).leaf())
    for (int c : tree_.node(id).children)
      if (const std::shared_ptr<NodeResult>& child = results_[static_cast<size_t>(c - 1)];
          child.use_count() == 1) {
        release(child->exposed);
        release(child->freeLeft);
      }
  if (r.error) {
    failed_ = true;
    OperationError error = *r.error;
    std::vector<int> vertices;
    for (VertexKey key : r.errorVertices) vertices.push_back(key == kNoVertex ? -1 : globalId(key));
    const std::string node = "partition node " + std::to_string(id) + ": ";
    if (!error.form.empty()) error.form = node + error.form;
    error.message = node + error.message;
    renumberVertices(error, vertices);  // the node's local ids become the mesh's
    return error;
  }
  return event;
}

void DivideAndConquer::stitch(int firstTriangle, const std::vector<std::pair<int, int>>& open) {
  for (const auto& [local, i] : open) {
    const int t = firstTriangle + local;
    const Triangle& tri = mesh_.triangle(t);
    const int a = tri[static_cast<size_t>((i + 1) % 3)], b = tri[static_cast<size_t>((i + 2) % 3)];
    const auto twin = openEdges_.find(directedEdgeKey(b, a));
    if (twin == openEdges_.end()) {
      openEdges_.emplace(directedEdgeKey(a, b), std::make_pair(t, i));
      continue;
    }
    const auto [u, k] = twin->second;
    mesh_.neighbours[static_cast<size_t>(t)][static_cast<size_t>(i)] = u;
    mesh_.neighbours[static_cast<size_t>(u)][static_cast<size_t>(k)] = t;
    openEdges_.erase(twin);
  }
}

}  // namespace fm
