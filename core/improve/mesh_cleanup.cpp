#include "core/improve/mesh_cleanup.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "core/geometry/predicates.h"
#include "core/improve/vertex_mobility.h"
#include "core/mesh/vertex_fan.h"
#include "core/quality/triangle_quality.h"

namespace fm {

namespace {

void setConstrained(TriMesh& mesh, int t, int edge, bool constrained) {
  std::uint8_t& flags = mesh.constrainedEdges[static_cast<size_t>(t)];
  const auto bit = static_cast<std::uint8_t>(1u << edge);
  flags = constrained ? static_cast<std::uint8_t>(flags | bit)
                      : static_cast<std::uint8_t>(flags & ~bit);
}

}  // namespace

MeshCleanup::MeshCleanup(TriMesh mesh, const CleanupOptions& options)
    : mesh_(std::move(mesh)), options_(options) {
  if (!mesh_.hasAdjacency()) mesh_.buildAdjacency();
  const size_t n = static_cast<size_t>(mesh_.numPoints());
  vertexTriangle_.assign(n, -1);
  for (int t = 0; t < mesh_.numTriangles(); ++t)
    for (int v : mesh_.triangle(t)) vertexTriangle_[static_cast<size_t>(v)] = t;
  const VertexMobility mobility(mesh_, BoundaryMode::Fixed);
  free_.resize(n);
  for (size_t v = 0; v < n; ++v)
    free_[v] = mobility.kind(static_cast<int>(v)) == VertexMobility::Kind::Free;
  vertexSegments_.resize(n);
  for (int s = 0; s < static_cast<int>(mesh_.segments.size()); ++s) {
    vertexSegments_[static_cast<size_t>(mesh_.segments[static_cast<size_t>(s)].a)].push_back(s);
    vertexSegments_[static_cast<size_t>(mesh_.segments[static_cast<size_t>(s)].b)].push_back(s);
  }
  phase_ = Phase::Collapse;
  if (!options_.collapseTinyEdges) nextPhase();
}

void MeshCleanup::nextPhase() {
  cursor_ = 0;
  changedThisSweep_ = false;
  if (phase_ == Phase::Collapse) {
    phase_ = Phase::Valence3;
    if (options_.removeValence3) return;
  }
  if (phase_ == Phase::Valence3) {
    phase_ = Phase::Balance;
    if (options_.balanceValence) {
      FlipOptions flips;
      flips.criterion = FlipCriterion::Valence;
      balancing_.emplace(std::exchange(mesh_, {}), flips);
      flipsBeforeBalancing_ = counts_.flips;
      if (!balancing_->done()) return;
    }
  }
  if (balancing_) {
    mesh_ = balancing_->releaseMesh();
    balancing_.reset();
  }
  phase_ = Phase::Done;
}

TriMesh MeshCleanup::releaseMesh() {
  if (balancing_) {
    mesh_ = balancing_->releaseMesh();
    balancing_.reset();
  }
  return std::exchange(mesh_, {});
}

double MeshCleanup::progress() const {
  return done() ? 1.0 : progress_;
}

double MeshCleanup::phaseProgress() const {
  switch (phase_) {
    case Phase::Collapse:
    case Phase::Valence3: {
      const double within = mesh_.numPoints() > 0 ? double(cursor_) / mesh_.numPoints() : 1.0;
      return ((phase_ == Phase::Collapse ? 0.0 : 1.0) + within) / 3.0;
    }
    case Phase::Balance:
      return (2.0 + balancing_->progress()) / 3.0;
    case Phase::Done:
      return 1.0;
  }
  return 1.0;
}

StepEvent MeshCleanup::step() {
  StepEvent event = stepPhase();
  // A repeated sweep starts its phase again; progress bars only move forward.
  progress_ = std::max(progress_, phaseProgress());
  return event;
}

StepEvent MeshCleanup::stepPhase() {
  if (phase_ == Phase::Balance) {
    StepEvent event = balancing_->step();
    counts_.flips = flipsBeforeBalancing_ + balancing_->counts().flips;
    if (balancing_->done()) nextPhase();
    return event;
  }
  LocalEdit edit;
  while (cursor_ < mesh_.numPoints()) {
    const int v = cursor_;
    if (free_[static_cast<size_t>(v)]) {
      // After an edit the vertex now at this id is looked at again before moving on.
      if (phase_ == Phase::Collapse && collapseShortestEdge(v, edit)) {
        ++counts_.collapses;
        changedThisSweep_ = true;
        return edit;
      }
      if (phase_ == Phase::Valence3 && removeIfValence3(v, edit)) {
        ++counts_.vertexRemovals;
        changedThisSweep_ = true;
        return edit;
      }
    }
    ++cursor_;
  }
  if (changedThisSweep_) {
    cursor_ = 0;
    changedThisSweep_ = false;
  } else {
    nextPhase();
  }
  return std::monostate{};
}

void MeshCleanup::collectStar(int v, std::vector<int>& triangles) const {
  collectVertexFan(mesh_, v, vertexTriangle_[static_cast<size_t>(v)], triangles);
}

void MeshCleanup::collectNeighbours(int v, const std::vector<int>& star,
                                    std::vector<int>& neighbours) const {
  // Each triangle's next corner counter-clockwise, plus the last one's previous corner when
  // the fan is open.
  neighbours.clear();
  for (int t : star) {
    const Triangle& tri = mesh_.triangle(t);
    neighbours.push_back(tri[(cornerOf(tri, v) + 1) % 3]);
  }
  if (star.empty()) return;
  const Triangle& last = mesh_.triangle(star.back());
  const int k = cornerOf(last, v);
  if (mesh_.neighbours[static_cast<size_t>(star.back())][static_cast<size_t>((k + 1) % 3)] < 0)
    neighbours.push_back(last[(k + 2) % 3]);
}

void MeshCleanup::joinAcross(int t, int u, int p, int q, bool constrained) {
  // Makes t and u neighbours across their common edge p-q (either may be -1).
  for (auto [from, to] : {std::pair{t, u}, std::pair{u, t}}) {
    if (from < 0) continue;
    const int e = edgeIndex(mesh_.triangle(from), p, q);
    mesh_.neighbours[static_cast<size_t>(from)][static_cast<size_t>(e)] = to;
    setConstrained(mesh_, from, e, constrained);
  }
}

std::pair<int, int> MeshCleanup::removeTriangle(int t) {
  const int last = mesh_.numTriangles() - 1;
  std::pair<int, int> moved{-1, -1};
  if (t != last) {
    const size_t to = static_cast<size_t>(t), from = static_cast<size_t>(last);
    mesh_.triangles[to] = mesh_.triangles[from];
    mesh_.tags[to] = mesh_.tags[from];
    mesh_.neighbours[to] = mesh_.neighbours[from];
    mesh_.constrainedEdges[to] = mesh_.constrainedEdges[from];
    const Triangle& tri = mesh_.triangles[to];
    for (int e = 0; e < 3; ++e) {
      const int across = mesh_.neighbours[to][static_cast<size_t>(e)];
      if (across < 0) continue;
      const int back = edgeIndex(mesh_.triangle(across), tri[(e + 1) % 3], tri[(e + 2) % 3]);
      mesh_.neighbours[static_cast<size_t>(across)][static_cast<size_t>(back)] = t;
    }
    for (int v : tri)
      if (vertexTriangle_[static_cast<size_t>(v)] == last)
        vertexTriangle_[static_cast<size_t>(v)] = t;
    moved = {last, t};
  }
  mesh_.triangles.pop_back();
  mesh_.tags.pop_back();
  mesh_.neighbours.pop_back();
  mesh_.constrainedEdges.pop_back();
  return moved;
}

int MeshCleanup::removeVertex(int v) {
  const int last = mesh_.numPoints() - 1;
  int moved = -1;
  if (v != last) {
    collectStar(last, starB_);
    for (int t : starB_) {
      Triangle& tri = mesh_.triangles[static_cast<size_t>(t)];
      tri[static_cast<size_t>(cornerOf(tri, last))] = v;
    }
    for (int s : vertexSegments_[static_cast<size_t>(last)]) {
      Segment& segment = mesh_.segments[static_cast<size_t>(s)];
      (segment.a == last ? segment.a : segment.b) = v;
    }
    const size_t to = static_cast<size_t>(v), from = static_cast<size_t>(last);
    mesh_.points[to] = mesh_.points[from];
    vertexTriangle_[to] = vertexTriangle_[from];
    free_[to] = free_[from];
    vertexSegments_[to] = std::move(vertexSegments_[from]);
    moved = last;
  }
  mesh_.points.pop_back();
  vertexTriangle_.pop_back();
  free_.pop_back();
  vertexSegments_.pop_back();
  return moved;
}

bool MeshCleanup::collapseShortestEdge(int v, LocalEdit& edit) {
  collectStar(v, starA_);
  collectNeighbours(v, starA_, ringA_);
  if (ringA_.size() < 3) return false;
  const Vec2 pv = mesh_.point(v);
  double total = 0.0, shortest = std::numeric_limits<double>::infinity();
  size_t shortestAt = 0;
  for (size_t i = 0; i < ringA_.size(); ++i) {
    const double length = (mesh_.point(ringA_[i]) - pv).norm();
    total += length;
    if (length < shortest) {
      shortest = length;
      shortestAt = i;
    }
  }
  if (shortest >= options_.tinyEdgeRatio * total / static_cast<double>(ringA_.size())) return false;

  // The edge v-w is edge (k + 2) of the star triangle t = (v, w, c): the quad is
  // t0 = (c, v, w) and t1 = (d, w, v).
  const int w = ringA_[shortestAt];
  const int t = starA_[shortestAt];
  const auto quad = edgeQuad(mesh_, t, (cornerOf(mesh_.triangle(t), v) + 2) % 3);
  if (!quad || quad->a != v || quad->b != w) return false;
  const int c = quad->c, d = quad->d;

  // Link condition: v and w share exactly the neighbours c and d, so the result is a manifold.
  collectStar(w, starB_);
  collectNeighbours(w, starB_, ringB_);
  int shared = 0;
  for (int u : ringA_)
    if (std::find(ringB_.begin(), ringB_.end(), u) != ringB_.end()) {
      if (u != c && u != d) return false;
      ++shared;
    }
  if (shared != 2) return false;

  const Vec2 target =
      free_[static_cast<size_t>(w)] ? Vec2(0.5 * (pv + mesh_.point(w))) : mesh_.point(w);
  auto corner = [&](int u) -> Vec2 { return u == v || u == w ? target : mesh_.point(u); };
  double worstBefore = std::numeric_limits<double>::infinity();
  double worstAfter = std::numeric_limits<double>::infinity();
  for (const std::vector<int>* star : {&starA_, &starB_})
    for (int s : *star) {
      const Triangle& tri = mesh_.triangle(s);
      const bool removed = s == quad->t0 || s == quad->t1;
      if (star == &starB_ && removed) continue;  // counted once, from v's star
      worstBefore = std::min(
          worstBefore, radiusRatio(mesh_.point(tri[0]), mesh_.point(tri[1]), mesh_.point(tri[2])));
      if (removed) continue;
      const Vec2 p0 = corner(tri[0]), p1 = corner(tri[1]), p2 = corner(tri[2]);
      if (orient2d(p0, p1, p2) <= 0) return false;
      worstAfter = std::min(worstAfter, radiusRatio(p0, p1, p2));
    }
  if (worstAfter < worstBefore) return false;

  // Outer neighbours of the two triangles that go: c-v and w-c merge into c-w, and v-d and
  // d-w into d-w.
  const auto n0 = mesh_.neighbours[static_cast<size_t>(quad->t0)];
  const auto n1 = mesh_.neighbours[static_cast<size_t>(quad->t1)];
  const int acrossWC = n0[static_cast<size_t>((quad->e0 + 1) % 3)];
  const int acrossCV = n0[static_cast<size_t>((quad->e0 + 2) % 3)];
  const int acrossVD = n1[static_cast<size_t>((quad->e1 + 1) % 3)];
  const int acrossDW = n1[static_cast<size_t>((quad->e1 + 2) % 3)];
  const bool constrainedCW = mesh_.isConstrained(quad->t0, (quad->e0 + 1) % 3) ||
                             mesh_.isConstrained(quad->t0, (quad->e0 + 2) % 3);
  const bool constrainedDW = mesh_.isConstrained(quad->t1, (quad->e1 + 1) % 3) ||
                             mesh_.isConstrained(quad->t1, (quad->e1 + 2) % 3);
  for (int s : starA_) {
    if (s == quad->t0 || s == quad->t1) continue;
    Triangle& tri = mesh_.triangles[static_cast<size_t>(s)];
    tri[static_cast<size_t>(cornerOf(tri, v))] = w;
  }
  joinAcross(acrossCV, acrossWC, c, w, constrainedCW);
  joinAcross(acrossVD, acrossDW, d, w, constrainedDW);
  mesh_.points[static_cast<size_t>(w)] = target;
  // v was free, so the triangles across its edges exist.
  vertexTriangle_[static_cast<size_t>(w)] = acrossCV;
  vertexTriangle_[static_cast<size_t>(c)] = acrossCV;
  vertexTriangle_[static_cast<size_t>(d)] = acrossVD;
  vertexTriangle_[static_cast<size_t>(v)] = -1;

  edit = LocalEdit{};
  edit.kind = LocalEdit::Kind::EdgeCollapse;
  edit.removedVertex = v;
  edit.position = target;
  edit.removedTriangles = {std::max(quad->t0, quad->t1), std::min(quad->t0, quad->t1)};
  std::vector<int> kept;
  if (recording_)
    for (const std::vector<int>* star : {&starA_, &starB_})
      for (int s : *star)
        if (s != quad->t0 && s != quad->t1) kept.push_back(s);
  edit.movedTriangles[0] = removeTriangle(edit.removedTriangles[0]);
  edit.movedTriangles[1] = removeTriangle(edit.removedTriangles[1]);
  edit.movedVertex = removeVertex(v);
  edit.keptVertex = w == edit.movedVertex ? v : w;
  if (recording_) edit.changedTriangles = changedTriangles(std::move(kept), edit);
  return true;
}

bool MeshCleanup::removeIfValence3(int v, LocalEdit& edit) {
  collectStar(v, starA_);
  if (starA_.size() != 3) return false;
  // The fan (v, a, b), (v, b, c), (v, c, a), counter-clockwise; their outer edges a-b, b-c,
  // c-a make the new triangle (a, b, c) in the first one's slot.
  std::array<int, 3> outer{}, across{};
  std::array<bool, 3> constrained{};
  for (size_t i = 0; i < 3; ++i) {
    const int t = starA_[i];
    const Triangle& tri = mesh_.triangle(t);
    const int k = cornerOf(tri, v);
    outer[i] = tri[(k + 1) % 3];
    across[i] = mesh_.neighbours[static_cast<size_t>(t)][static_cast<size_t>(k)];
    constrained[i] = mesh_.isConstrained(t, k);
  }
  const int a = outer[0], b = outer[1], c = outer[2];
  if (orient2d(mesh_.point(a), mesh_.point(b), mesh_.point(c)) <= 0) return false;

  const int kept = starA_[0];
  const size_t slot = static_cast<size_t>(kept);
  mesh_.triangles[slot] = {a, b, c};
  mesh_.neighbours[slot] = {across[1], across[2], across[0]};
  mesh_.constrainedEdges[slot] = static_cast<std::uint8_t>(
      (constrained[1] ? 1u : 0u) | (constrained[2] ? 2u : 0u) | (constrained[0] ? 4u : 0u));
  joinAcross(kept, across[1], b, c, constrained[1]);
  joinAcross(kept, across[2], c, a, constrained[2]);
  for (int u : {a, b, c}) vertexTriangle_[static_cast<size_t>(u)] = kept;
  vertexTriangle_[static_cast<size_t>(v)] = -1;

  edit = LocalEdit{};
  edit.kind = LocalEdit::Kind::VertexRemoval;
  edit.removedVertex = v;
  edit.position = mesh_.point(v);
  edit.removedTriangles = {std::max(starA_[1], starA_[2]), std::min(starA_[1], starA_[2])};
  edit.movedTriangles[0] = removeTriangle(edit.removedTriangles[0]);
  edit.movedTriangles[1] = removeTriangle(edit.removedTriangles[1]);
  edit.movedVertex = removeVertex(v);
  if (recording_) edit.changedTriangles = changedTriangles({kept}, edit);
  return true;
}

std::vector<int> MeshCleanup::changedTriangles(std::vector<int> kept, const LocalEdit& edit) const {
  // The removals moved the last triangle into each freed slot, one after the other.
  for (const auto& [from, to] : edit.movedTriangles) {
    if (from < 0) continue;
    std::replace(kept.begin(), kept.end(), from, to);
    kept.push_back(to);
  }
  if (edit.movedVertex >= 0) {
    std::vector<int> renumbered;
    collectStar(edit.removedVertex, renumbered);
    kept.insert(kept.end(), renumbered.begin(), renumbered.end());
  }
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  return kept;
}

}  // namespace fm
