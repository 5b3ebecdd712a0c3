#include "core/hybrid/hybrid_mesher.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/geometry/predicates.h"
#include "core/improve/vertex_stars.h"
#include "core/quality/triangle_quality.h"

namespace fm {

namespace {

constexpr double kEquilateralArea = 0.4330127018922193;  // sqrt(3) / 4

}  // namespace

HybridMesher::HybridMesher(std::shared_ptr<const Domain> domain,
                           std::shared_ptr<const DomainTopology> topology,
                           const HybridOptions& options)
    : domain_(std::move(domain)), topology_(std::move(topology)), options_(options) {
  cdt_ = std::make_unique<DelaunayMesher>(domain_, topology_, DelaunayMesher::Mode::Triangulate);
  if (cdt_->done()) startMeshing();
}

HybridMesher::HybridMesher(const HybridMesher& other)
    : Operation(other),
      domain_(other.domain_),
      topology_(other.topology_),
      options_(other.options_),
      recording_(other.recording_),
      cdt_(other.cdt_ ? std::make_unique<DelaunayMesher>(*other.cdt_) : nullptr),
      flipper_(other.flipper_),
      mesh_(other.mesh_),
      sizes_(other.sizes_),
      pinned_(other.pinned_),
      dirichlet_(other.dirichlet_),
      phase_(other.phase_),
      lastStepPhase_(other.lastStepPhase_),
      round_(other.round_),
      pass_(other.pass_),
      sweep_(other.sweep_),
      pending_(other.pending_),
      insertedThisRound_(other.insertedThisRound_),
      report_(other.report_) {}

void HybridMesher::setRecording(bool on) {
  recording_ = on;
  if (cdt_) cdt_->setRecording(on);
}

double HybridMesher::progress() const {
  if (phase_ == Phase::Done) return 1.0;
  if (phase_ == Phase::Triangulate) return 0.1 * cdt_->progress();
  // The number of rounds is not known ahead; a curve that rises with them.
  return 0.1 + 0.9 * static_cast<double>(round_) / static_cast<double>(round_ + 5);
}

const TriMesh& HybridMesher::mesh() const {
  if (phase_ == Phase::Triangulate) return cdt_->mesh();
  if (flipper_) return flipper_->mesh();
  return mesh_;
}

StepEvent HybridMesher::step() {
  if (phase_ != Phase::Done) lastStepPhase_ = phase_;
  switch (phase_) {
    case Phase::Triangulate:
      return triangulateStep();
    case Phase::Insert:
      return insertStep();
    case Phase::Smooth:
      return smoothStep();
    case Phase::Reconnect:
      return reconnectStep();
    case Phase::Done:
      break;
  }
  return {};
}

StepEvent HybridMesher::triangulateStep() {
  StepEvent event = cdt_->step();
  if (std::holds_alternative<OperationError>(event)) {
    phase_ = Phase::Done;
    return event;
  }
  if (cdt_->done()) startMeshing();
  return event;
}

// The constrained Delaunay triangulation of the boundary nodes is done: its nodes get their
// sizes, and the first round starts.
void HybridMesher::startMeshing() {
  mesh_ = cdt_->mesh();
  cdt_.reset();
  if (!mesh_.hasAdjacency()) mesh_.buildAdjacency();
  const size_t n = static_cast<size_t>(mesh_.numPoints());
  std::vector<double> length(n, 0.0);
  std::vector<int> count(n, 0);
  for (const Segment& s : mesh_.segments) {
    const double l = (mesh_.point(s.a) - mesh_.point(s.b)).norm();
    for (int v : {s.a, s.b}) {
      length[static_cast<size_t>(v)] += l;
      ++count[static_cast<size_t>(v)];
    }
  }
  double sum = 0.0;
  int boundary = 0;
  dirichlet_.assign(n, 0);
  for (size_t v = 0; v < n; ++v)
    if (count[v] > 0) {
      dirichlet_[v] = 1;
      sum += length[v] / count[v];
      ++boundary;
    }
  // The other nodes (isolated domain vertices) start at the boundary's mean; the Laplace sweeps
  // give them their value.
  const double mean = boundary > 0 ? sum / boundary : 1.0;
  sizes_.assign(n, mean);
  for (size_t v = 0; v < n; ++v)
    if (dirichlet_[v]) sizes_[v] = length[v] / count[v];
  // Every domain vertex keeps its place (the mesh must have it exactly); so does every node on a
  // segment (the CDT adds none, but a domain vertex on a segment splits it).
  pinned_.assign(n, 1);
  round_ = 0;
  startRound();
}

void HybridMesher::startRound() {
  ++round_;
  pass_ = 1;
  sweep_ = 0;
  insertedThisRound_ = 0;
  phase_ = Phase::Insert;
  if (!collectTooLarge()) {
    pass_ = options_.insertionsPerRound;
    phase_ = Phase::Smooth;
  }
}

bool HybridMesher::tooLarge(int t) const {
  const Triangle& c = mesh_.triangle(t);
  const double s = std::max({sizes_[static_cast<size_t>(c[0])], sizes_[static_cast<size_t>(c[1])],
                             sizes_[static_cast<size_t>(c[2])]});
  const double area = signedArea(mesh_.point(c[0]), mesh_.point(c[1]), mesh_.point(c[2]));
  return area > options_.areaFactor * kEquilateralArea * s * s;
}

bool HybridMesher::collectTooLarge() {
  pending_.clear();
  for (int t = mesh_.numTriangles() - 1; t >= 0; --t)
    if (tooLarge(t)) pending_.push_back(t);
  return !pending_.empty();
}

// One centroid: triangle t = (a, b, c) becomes (a, b, p), and (b, c, p), (c, a, p) are added.
StepEvent HybridMesher::insertStep() {
  const int t = pending_.back();
  pending_.pop_back();
  const Triangle c = mesh_.triangle(t);
  const Vec2 a = mesh_.point(c[0]), b = mesh_.point(c[1]), d = mesh_.point(c[2]);
  const Vec2 p = (a + b + d) / 3.0;
  double weight = 0.0, size = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double w = 1.0 / (mesh_.point(c[k]) - p).norm();
    weight += w;
    size += w * sizes_[static_cast<size_t>(c[k])];
  }
  const int v = mesh_.addPoint(p);
  sizes_.push_back(size / weight);
  pinned_.push_back(0);
  dirichlet_.push_back(0);

  const int tag = mesh_.tags[static_cast<size_t>(t)];
  const std::array<int, 3> across = mesh_.neighbours[static_cast<size_t>(t)];
  const std::uint8_t flags = mesh_.constrainedEdges[static_cast<size_t>(t)];
  const int t1 = mesh_.addTriangle(c[1], c[2], v, tag);
  const int t2 = mesh_.addTriangle(c[2], c[0], v, tag);
  mesh_.triangles[static_cast<size_t>(t)] = {c[0], c[1], v};
  // Edge 2 of each child is an edge of t: a-b (t's edge 2), b-c (edge 0), c-a (edge 1).
  auto outer = [&](int child, int oldEdge) -> std::uint8_t {
    const int other = across[static_cast<size_t>(oldEdge)];
    if (other >= 0) {
      auto& back = mesh_.neighbours[static_cast<size_t>(other)];
      for (int& n : back)
        if (n == t) n = child;
    }
    return static_cast<std::uint8_t>(((flags >> oldEdge) & 1u) << 2);
  };
  mesh_.neighbours[static_cast<size_t>(t)] = {t1, t2, across[2]};
  mesh_.neighbours.push_back({t2, t, across[0]});
  mesh_.neighbours.push_back({t, t1, across[1]});
  mesh_.constrainedEdges[static_cast<size_t>(t)] = outer(t, 2);
  mesh_.constrainedEdges.push_back(outer(t1, 0));
  mesh_.constrainedEdges.push_back(outer(t2, 1));
  ++insertedThisRound_;
  ++report_.centroids;

  InsertionStep step;
  step.reason = InsertionStep::Reason::TooLarge;
  step.vertex = v;
  step.position = p;
  step.trianglesRemoved = {t};
  step.trianglesAdded = {t, t1, t2};
  step.badTriangle = c;
  if (recording_) {
    step.cavity = {c};
    step.fan = {mesh_.triangle(t), mesh_.triangle(t1), mesh_.triangle(t2)};
  }

  if (pending_.empty()) {
    if (pass_ < options_.insertionsPerRound && (++pass_, collectTooLarge())) return step;
    pass_ = options_.insertionsPerRound;
    phase_ = Phase::Smooth;
  }
  return step;
}

// One Gauss-Seidel Laplace sweep: every free node to the mean of its neighbours (refused when a
// triangle of its star would fold), every size but the boundary's to the mean of its neighbours'.
StepEvent HybridMesher::smoothStep() {
  const VertexStars stars(mesh_);
  // Full Laplace steps at first; after relaxedAfter rounds each round's steps shrink
  // geometrically, so that the moves, and the centroids they ask for, die out.
  const int late = round_ - options_.relaxedAfter;
  const double relaxation = late > 0 ? std::pow(options_.relaxation, late) : 1.0;
  VertexMove largest;
  double maxMove = 0.0, maxChange = 0.0;
  for (int v = 0; v < mesh_.numPoints(); ++v) {
    const auto star = stars.star(v);
    if (star.empty()) continue;
    const size_t sv = static_cast<size_t>(v);
    // Each triangle (v, next, prev) names one neighbour as next: in a closed fan every neighbour
    // once, in an open one (a boundary node, pinned) all but the last.
    Vec2 centre(0, 0);
    double size = 0.0;
    for (const VertexStars::Corner& k : star) {
      centre += mesh_.point(k.next);
      size += sizes_[static_cast<size_t>(k.next)];
    }
    centre /= static_cast<double>(star.size());
    size /= static_cast<double>(star.size());
    if (!dirichlet_[sv]) {
      maxChange = std::max(maxChange, std::abs(size - sizes_[sv]) / sizes_[sv]);
      sizes_[sv] = size;
    }
    if (pinned_[sv]) continue;
    centre = mesh_.point(v) + relaxation * (centre - mesh_.point(v));
    bool valid = true;
    for (const VertexStars::Corner& k : star)
      if (orient2dSign(centre, mesh_.point(k.next), mesh_.point(k.prev)) <= 0) {
        valid = false;
        break;
      }
    if (!valid) {
      ++report_.rejectedMoves;
      continue;
    }
    const double move = (centre - mesh_.point(v)).norm() / sizes_[sv];
    if (move > maxMove) {
      maxMove = move;
      largest = {v, mesh_.point(v), centre, true};
    }
    mesh_.points[sv] = centre;
  }
  report_.lastMove = maxMove;
  report_.lastSizeChange = maxChange;
  if (++sweep_ >= options_.sweepsPerRound) {
    phase_ = Phase::Reconnect;
    flipper_.emplace(std::move(mesh_), FlipOptions{});
    mesh_ = {};
  }
  if (largest.vertex < 0) return {};
  return largest;
}

// One Delaunay flip (the segments are constrained edges: never flipped). The edges that need
// none are tested within the same step.
StepEvent HybridMesher::reconnectStep() {
  while (!flipper_->done()) {
    StepEvent event = flipper_->step();
    if (std::holds_alternative<EdgeFlip>(event)) {
      ++report_.flips;
      if (flipper_->done()) endRound(event);
      return event;
    }
  }
  StepEvent event;
  endRound(event);
  return event;
}

void HybridMesher::endRound(StepEvent& event) {
  mesh_ = flipper_->releaseMesh();
  flipper_.reset();
  report_.rounds = round_;
  if (insertedThisRound_ == 0 && report_.lastMove < options_.tolerance &&
      report_.lastSizeChange < options_.tolerance) {
    report_.converged = true;
    phase_ = Phase::Done;
    return;
  }
  if (round_ >= options_.maxRounds) {
    phase_ = Phase::Done;
    char text[200];
    std::snprintf(text, sizeof text,
                  "the hybrid did not converge in %d rounds (the last inserted %lld nodes, moved "
                  "one by %.3g of its size, changed a size by %.3g)",
                  round_, static_cast<long long>(insertedThisRound_), report_.lastMove,
                  report_.lastSizeChange);
    event = operationError(OperationError::Kind::NotConverged, text, Vec2(0, 0));
    return;
  }
  startRound();
}

}  // namespace fm
