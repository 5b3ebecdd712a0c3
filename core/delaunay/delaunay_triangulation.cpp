#include "core/delaunay/delaunay_triangulation.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/predicates.h"

namespace fm {

namespace {

constexpr int next(int i) {
  return i == 2 ? 0 : i + 1;
}
constexpr int prev(int i) {
  return i == 0 ? 2 : i - 1;
}

std::uint64_t directedKey(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

int cornerIndex(const std::array<int, 3>& c, int v) {
  return c[0] == v ? 0 : c[1] == v ? 1 : c[2] == v ? 2 : -1;
}

}  // namespace

DelaunayTriangulation::DelaunayTriangulation(const BBox& bounds) {
  Vec2 centre(0, 0);
  double extent = 1.0;
  if (!bounds.empty()) {
    centre = bounds.center();
    extent = std::max(bounds.size().x(), bounds.size().y());
    if (!(extent > 0)) extent = std::max(1.0, centre.cwiseAbs().maxCoeff());
  }
  // Far enough that the corners' circles rarely reach the points' hull; any size is exact.
  const double m = 64.0 * extent;
  points_ = {centre + Vec2(-2 * m, -m), centre + Vec2(2 * m, -m), centre + Vec2(0, 2 * m)};
  vertexTriangle_ = {0, 0, 0};
  corners_.push_back({0, 1, 2});
  neighbours_.push_back({kNone, kNone, kNone});
  labels_.push_back({-1, -1, -1});
  tags_.push_back(-1);
}

int DelaunayTriangulation::newSlot() {
  if (!freeSlots_.empty()) {
    const int t = freeSlots_.back();
    freeSlots_.pop_back();
    return t;
  }
  corners_.push_back({-1, -1, -1});
  neighbours_.push_back({kNone, kNone, kNone});
  labels_.push_back({-1, -1, -1});
  tags_.push_back(-1);
  return numSlots() - 1;
}

void DelaunayTriangulation::setTriangle(int t, int a, int b, int c) {
  corners_[static_cast<size_t>(t)] = {a, b, c};
  labels_[static_cast<size_t>(t)] = {-1, -1, -1};
  vertexTriangle_[static_cast<size_t>(a)] = t;
  vertexTriangle_[static_cast<size_t>(b)] = t;
  vertexTriangle_[static_cast<size_t>(c)] = t;
}

void DelaunayTriangulation::link(int t, int edge, int other, int otherEdge) {
  neighbours_[static_cast<size_t>(t)][edge] = other;
  if (other != kNone) neighbours_[static_cast<size_t>(other)][otherEdge] = t;
}

int DelaunayTriangulation::edgeIndexTowards(int t, int other) const {
  const auto& n = neighbours_[static_cast<size_t>(t)];
  return n[0] == other ? 0 : n[1] == other ? 1 : 2;
}

int DelaunayTriangulation::locate(const Vec2& p, int start) const {
  int t = start != kNone && start < numSlots() && alive(start) ? start : lastTriangle_;
  if (t >= numSlots() || !alive(t)) {
    t = 0;
    while (!alive(t)) ++t;
  }
  // A visibility walk; the random first edge keeps it from cycling on any triangulation.
  for (;;) {
    walkState_ ^= walkState_ << 13;
    walkState_ ^= walkState_ >> 7;
    walkState_ ^= walkState_ << 17;
    const int first = static_cast<int>(walkState_ % 3);
    const auto& c = corners(t);
    int moved = kNone;
    for (int k = 0; k < 3; ++k) {
      const int i = (first + k) % 3;
      if (orient2d(point(c[next(i)]), point(c[prev(i)]), p) < 0) {
        moved = neighbour(t, i);
        break;
      }
    }
    if (moved == kNone) {
      lastTriangle_ = t;
      return t;
    }
    t = moved;
  }
}

void DelaunayTriangulation::growCavity(const Vec2& p, const int* seeds, int seedCount, bool grow,
                                       Cavity& cavity) {
  cavity.triangles.clear();
  cavity.constrainedBoundary.clear();
  boundary_.clear();
  if (mark_.size() < corners_.size()) mark_.resize(corners_.size() * 2, 0);
  if (epoch_ >= 0xfffffff0u) {
    std::fill(mark_.begin(), mark_.end(), 0);
    epoch_ = 0;
  }
  epoch_ += 2;
  const std::uint32_t in = epoch_, out = epoch_ + 1;
  stack_.clear();
  for (int s = 0; s < seedCount; ++s) {
    mark_[static_cast<size_t>(seeds[s])] = in;
    cavity.triangles.push_back(seeds[s]);
    stack_.push_back(seeds[s]);
  }
  while (!stack_.empty()) {
    const int t = stack_.back();
    stack_.pop_back();
    const auto c = corners(t);
    for (int i = 0; i < 3; ++i) {
      const int nb = neighbour(t, i);
      if (nb != kNone && mark_[static_cast<size_t>(nb)] == in) continue;
      if (nb != kNone && grow && !constrained(t, i) && mark_[static_cast<size_t>(nb)] != out) {
        const auto& d = corners(nb);
        if (incircle(point(d[0]), point(d[1]), point(d[2]), p) > 0) {
          mark_[static_cast<size_t>(nb)] = in;
          cavity.triangles.push_back(nb);
          stack_.push_back(nb);
          continue;
        }
        mark_[static_cast<size_t>(nb)] = out;
      }
      const int a = c[next(i)], b = c[prev(i)];
      boundary_.push_back({a, b, nb, nb == kNone ? -1 : edgeIndexTowards(nb, t), label(t, i),
                           tags_[static_cast<size_t>(t)]});
      if (constrained(t, i)) cavity.constrainedBoundary.push_back({a, b});
    }
  }
  // An edge between two seeds that are both in the cavity was skipped both ways; the boundary
  // is what is left. The point must see every boundary edge from its left.
  cavity.containsPoint = true;
  for (const BoundaryEdge& e : boundary_)
    if (!(orient2d(point(e.a), point(e.b), p) > 0)) {
      cavity.containsPoint = false;
      break;
    }
}

void DelaunayTriangulation::findCavity(const Vec2& p, int t, Cavity& cavity) {
  growCavity(p, &t, 1, true, cavity);
}

int DelaunayTriangulation::insertInCavity(const Vec2& p, const Cavity& cavity) {
  if (!cavity.containsPoint) return kNone;
  return fillCavity(addPoint(p), cavity.triangles, kNone, kNone, -1);
}

int DelaunayTriangulation::fillCavity(int v, const std::vector<int>& cavity, int edgeA, int edgeB,
                                      int edgeLabel) {
  change_.removedSlots = cavity;
  change_.removed.clear();
  if (recording_)
    for (int t : cavity) change_.removed.push_back(corners(t));
  for (int t : cavity) {
    corners_[static_cast<size_t>(t)] = {-1, -1, -1};
    freeSlots_.push_back(t);
  }
  if (vertexScratch_.size() < points_.size()) vertexScratch_.resize(points_.size() * 2, -1);
  change_.added.clear();
  for (const BoundaryEdge& e : boundary_) {
    const int t = newSlot();
    setTriangle(t, e.a, e.b, v);
    tags_[static_cast<size_t>(t)] = e.tag;
    labels_[static_cast<size_t>(t)][2] = e.label;
    link(t, 2, e.outside, e.outsideEdge);
    vertexScratch_[static_cast<size_t>(e.a)] = static_cast<int>(change_.added.size());
    change_.added.push_back(t);
  }
  // Triangle (a, b, v): edge 0 is (b, v), shared with the triangle that starts at b; edge 1 is
  // (v, a), shared with the one that ends at a.
  for (size_t j = 0; j < boundary_.size(); ++j) {
    const int t = change_.added[j];
    const int b = boundary_[j].b;
    const int other = change_.added[static_cast<size_t>(vertexScratch_[static_cast<size_t>(b)])];
    link(t, 0, other, 1);
    if (b == edgeA || b == edgeB) {
      labels_[static_cast<size_t>(t)][0] = edgeLabel;
      labels_[static_cast<size_t>(other)][1] = edgeLabel;
    }
  }
  lastTriangle_ = change_.added.front();
  return v;
}

int DelaunayTriangulation::addPoint(const Vec2& p) {
  points_.push_back(p);
  vertexTriangle_.push_back(kNone);
  return numVertices() - 1;
}

DelaunayTriangulation::Insertion DelaunayTriangulation::insert(const Vec2& p, int start) {
  Insertion result;
  const int t = locate(p, start);
  for (int v : corners(t))
    if (point(v) == p) {
      result.vertex = v;
      result.existing = true;
      return result;
    }
  return insertVertex(addPoint(p), t);
}

DelaunayTriangulation::Insertion DelaunayTriangulation::insertVertex(int v, int start) {
  Insertion result;
  const Vec2 p = point(v);
  const int t = locate(p, start);
  const auto c = corners(t);
  for (int u : c)
    if (point(u) == p) {
      result.vertex = u;
      result.existing = true;
      return result;
    }
  for (int i = 0; i < 3; ++i)
    if (constrained(t, i) && orient2d(point(c[next(i)]), point(c[prev(i)]), p) == 0) {
      result.vertex = splitEdgeAt(c[next(i)], c[prev(i)], v);
      result.onConstraint = true;
      return result;
    }
  findCavity(p, t, cavity_);
  if (cavity_.containsPoint) result.vertex = fillCavity(v, cavity_.triangles, kNone, kNone, -1);
  return result;
}

int DelaunayTriangulation::splitConstrainedEdge(int a, int b, const Vec2& p) {
  const int v = addPoint(p);
  const int made = splitEdgeAt(a, b, v);
  if (made == kNone) {
    points_.pop_back();
    vertexTriangle_.pop_back();
  }
  return made;
}

int DelaunayTriangulation::splitEdgeAt(int a, int b, int v) {
  const auto [t, i] = findEdge(a, b);
  if (t == kNone || !constrained(t, i)) return kNone;
  const Vec2 p = point(v);
  const int edgeLabel = label(t, i);
  const int other = neighbour(t, i);
  const int seeds[2] = {t, other};
  const int seedCount = other == kNone ? 1 : 2;
  // The full Bowyer-Watson cavity on both sides (ab is inside it, not on its border); if
  // rounding put p where that cavity cannot take it, the two triangles of the edge alone.
  for (bool grow : {true, false}) {
    growCavity(p, seeds, seedCount, grow, cavity_);
    if (cavity_.containsPoint) return fillCavity(v, cavity_.triangles, a, b, edgeLabel);
  }
  return kNone;
}

std::pair<int, int> DelaunayTriangulation::findEdge(int a, int b) const {
  const int start = triangleOf(a);
  if (start == kNone) return {kNone, -1};
  // Around a both ways: the fan is a cycle inside the enclosing triangle, open at its corners.
  for (int direction = 0; direction < 2; ++direction) {
    int t = start;
    do {
      const auto& c = corners(t);
      const int i = cornerIndex(c, a);
      if (c[next(i)] == b) return {t, prev(i)};
      if (c[prev(i)] == b) {
        const int u = neighbour(t, next(i));
        if (u != kNone) return {u, edgeIndexTowards(u, t)};
      }
      t = direction == 0 ? neighbour(t, next(i)) : neighbour(t, prev(i));
    } while (t != kNone && t != start);
    if (t == start) break;
  }
  return {kNone, -1};
}

bool DelaunayTriangulation::insertConstraint(int a, int b, int edgeLabel) {
  for (int guard = 0; a != b && guard <= numVertices(); ++guard) {
    int reached = kNone;
    if (!insertSegmentPiece(a, b, edgeLabel, reached)) return false;
    a = reached;
  }
  return a == b;
}

bool DelaunayTriangulation::insertSegmentPiece(int a, int b, int edgeLabel, int& reached) {
  auto markEdge = [&](int u, int w) {
    const auto [t, i] = findEdge(u, w);
    labels_[static_cast<size_t>(t)][i] = edgeLabel;
    const int o = neighbour(t, i);
    if (o != kNone) labels_[static_cast<size_t>(o)][edgeIndexTowards(o, t)] = edgeLabel;
  };
  if (findEdge(a, b).first != kNone) {
    markEdge(a, b);
    reached = b;
    return true;
  }
  const Vec2& pa = point(a);
  const Vec2& pb = point(b);
  // The triangle around a whose far edge ab crosses, or a vertex exactly on ab next to a.
  int t = triangleOf(a);
  int right = kNone, left = kNone;
  const int start = t;
  do {
    const auto& c = corners(t);
    const int i = cornerIndex(c, a);
    const int v1 = c[next(i)], v2 = c[prev(i)];
    const double o1 = orient2d(pa, pb, point(v1));
    if (o1 == 0 && (point(v1) - pa).dot(pb - pa) > 0) {
      markEdge(a, v1);
      reached = v1;
      return true;
    }
    const double o2 = orient2d(pa, pb, point(v2));
    if (o1 < 0 && o2 > 0) {
      right = v1;
      left = v2;
      break;
    }
    t = neighbour(t, next(i));
  } while (t != kNone && t != start);
  if (right == kNone) return false;

  // Walk along ab, collecting the crossed triangles and the vertices on each side.
  std::vector<int> crossed{t};
  std::vector<int> leftChain{left}, rightChain{right};
  int edge = cornerIndex(corners(t), a);
  int end = kNone;
  for (;;) {
    if (constrained(t, edge)) return false;  // ab crosses a constrained edge
    const int nb = neighbour(t, edge);
    if (nb == kNone) return false;
    const auto& c = corners(nb);
    const int wi = (c[0] != left && c[0] != right) ? 0 : (c[1] != left && c[1] != right) ? 1 : 2;
    const int w = c[wi];
    crossed.push_back(nb);
    t = nb;
    if (w == b) {
      end = b;
      break;
    }
    const double o = orient2d(pa, pb, point(w));
    if (o == 0) {
      end = w;
      break;
    }
    if (o < 0) {
      rightChain.push_back(w);
      edge = cornerIndex(c, right);  // next crossed edge: (w, left), opposite the old right
      right = w;
    } else {
      leftChain.push_back(w);
      edge = cornerIndex(c, left);
      left = w;
    }
  }

  // The crossed triangles' outer edges, to sew the new ones to.
  if (mark_.size() < corners_.size()) mark_.resize(corners_.size() * 2, 0);
  epoch_ += 2;
  for (int x : crossed) mark_[static_cast<size_t>(x)] = epoch_;
  halfEdges_.clear();
  struct Outer {
    int outside, outsideEdge, edgeLabel;
  };
  std::unordered_map<std::uint64_t, Outer> outer;
  const int tag = tags_[static_cast<size_t>(crossed.front())];
  change_.removedSlots = crossed;
  change_.removed.clear();
  for (int x : crossed) {
    const auto& c = corners(x);
    if (recording_) change_.removed.push_back(c);
    for (int i = 0; i < 3; ++i) {
      const int nb = neighbour(x, i);
      if (nb != kNone && mark_[static_cast<size_t>(nb)] == epoch_) continue;
      outer[directedKey(c[next(i)], c[prev(i)])] = {nb, nb == kNone ? -1 : edgeIndexTowards(nb, x),
                                                    label(x, i)};
    }
  }
  std::vector<std::array<int, 3>> made;
  std::reverse(leftChain.begin(), leftChain.end());
  triangulatePseudoPolygon(a, end, leftChain, 0, leftChain.size(), made);
  triangulatePseudoPolygon(end, a, rightChain, 0, rightChain.size(), made);

  for (int x : crossed) corners_[static_cast<size_t>(x)] = {-1, -1, -1};
  change_.added.clear();
  for (size_t k = 0; k < made.size(); ++k) {
    const int x = crossed[k];
    const auto& c = made[k];
    setTriangle(x, c[0], c[1], c[2]);
    tags_[static_cast<size_t>(x)] = tag;
    change_.added.push_back(x);
    for (int i = 0; i < 3; ++i) {
      const int u = c[next(i)], w = c[prev(i)];
      if (auto found = outer.find(directedKey(u, w)); found != outer.end()) {
        link(x, i, found->second.outside, found->second.outsideEdge);
        labels_[static_cast<size_t>(x)][i] = found->second.edgeLabel;
        continue;
      }
      if ((u == a && w == end) || (u == end && w == a))
        labels_[static_cast<size_t>(x)][i] = edgeLabel;
      if (auto twin = halfEdges_.find(directedKey(w, u)); twin != halfEdges_.end()) {
        link(x, i, twin->second.first, twin->second.second);
        halfEdges_.erase(twin);
      } else {
        halfEdges_[directedKey(u, w)] = {x, i};
      }
    }
  }
  lastTriangle_ = crossed.front();
  reached = end;
  return true;
}

void DelaunayTriangulation::triangulatePseudoPolygon(int p, int q, const std::vector<int>& chain,
                                                     size_t begin, size_t end,
                                                     std::vector<std::array<int, 3>>& out) const {
  if (begin >= end) return;
  size_t c = begin;
  for (size_t d = begin + 1; d < end; ++d)
    if (incircle(point(p), point(q), point(chain[c]), point(chain[d])) > 0) c = d;
  out.push_back({p, q, chain[c]});
  triangulatePseudoPolygon(chain[c], q, chain, begin, c, out);
  triangulatePseudoPolygon(p, chain[c], chain, c + 1, end, out);
}

}  // namespace fm
