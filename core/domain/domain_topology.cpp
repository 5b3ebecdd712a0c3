#include "core/domain/domain_topology.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/domain/segment_quadtree.h"
#include "core/geometry/predicates.h"

namespace fm {

namespace {

// Lexicographic (y, x): the "lowest, then leftmost" order.
bool lowerThan(const Vec2& p, const Vec2& q) {
  return p.y() < q.y() || (p.y() == q.y() && p.x() < q.x());
}

// The segment graph as half-edges: kept segment k gives half-edge 2k (a -> b) and 2k + 1
// (b -> a), so twin(h) = h ^ 1. Around each vertex the outgoing half-edges are sorted
// counter-clockwise from the +x axis by exact comparisons.
class HalfEdgeGraph {
 public:
  explicit HalfEdgeGraph(const Domain& domain) : domain_(domain) {
    const int numVertices = static_cast<int>(domain.vertices.size());
    std::vector<std::pair<long long, int>> keys;
    for (int s = 0; s < static_cast<int>(domain.segments.size()); ++s) {
      const Segment& seg = domain.segments[static_cast<size_t>(s)];
      if (seg.a < 0 || seg.b < 0 || seg.a >= numVertices || seg.b >= numVertices || seg.a == seg.b)
        continue;
      const Vec2 &a = domain.point(seg.a), &b = domain.point(seg.b);
      if (!finite(a) || !finite(b) || a == b) continue;
      keys.push_back(
          {static_cast<long long>(std::min(seg.a, seg.b)) * numVertices + std::max(seg.a, seg.b),
           s});
    }
    // A repeated segment between the same two vertices adds nothing to the graph.
    std::stable_sort(keys.begin(), keys.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    for (size_t i = 0; i < keys.size(); ++i)
      if (i == 0 || keys[i].first != keys[i - 1].first) segments_.push_back(keys[i].second);
    std::sort(segments_.begin(), segments_.end());

    const size_t numHalfEdges = 2 * segments_.size();
    origin_.resize(numHalfEdges);
    for (size_t k = 0; k < segments_.size(); ++k) {
      const Segment& seg = domain.segments[static_cast<size_t>(segments_[k])];
      origin_[2 * k] = seg.a;
      origin_[2 * k + 1] = seg.b;
    }
    outStart_.assign(static_cast<size_t>(numVertices) + 1, 0);
    for (int v : origin_) ++outStart_[static_cast<size_t>(v) + 1];
    std::partial_sum(outStart_.begin(), outStart_.end(), outStart_.begin());
    outEdges_.resize(numHalfEdges);
    std::vector<int> fill(outStart_.begin(), outStart_.end() - 1);
    for (size_t h = 0; h < numHalfEdges; ++h)
      outEdges_[static_cast<size_t>(fill[static_cast<size_t>(origin_[h])]++)] = static_cast<int>(h);
    rank_.resize(numHalfEdges);
    for (int v = 0; v < numVertices; ++v) {
      const auto first = outEdges_.begin() + outStart_[static_cast<size_t>(v)];
      const auto last = outEdges_.begin() + outStart_[static_cast<size_t>(v) + 1];
      const Vec2& o = domain.point(v);
      std::sort(first, last, [&](int g, int h) {
        const Vec2 &p = position(target(g)), &q = position(target(h));
        const bool gu = upperHalf(o, p), hu = upperHalf(o, q);
        if (gu != hu) return gu;
        const int turn = sign(orient2d(o, p, q));
        return turn != 0 ? turn > 0 : g < h;
      });
      for (auto it = first; it != last; ++it)
        rank_[static_cast<size_t>(*it)] = static_cast<int>(it - first);
    }
  }

  int numHalfEdges() const { return static_cast<int>(origin_.size()); }
  int numSegments() const { return static_cast<int>(segments_.size()); }
  int segmentId(int k) const { return segments_[static_cast<size_t>(k)]; }
  int origin(int h) const { return origin_[static_cast<size_t>(h)]; }
  int target(int h) const { return origin_[static_cast<size_t>(h ^ 1)]; }
  const Vec2& position(int v) const { return domain_.point(v); }
  int degree(int v) const {
    return outStart_[static_cast<size_t>(v) + 1] - outStart_[static_cast<size_t>(v)];
  }
  // The i-th outgoing half-edge of v, counter-clockwise from +x.
  int out(int v, int i) const {
    return outEdges_[static_cast<size_t>(outStart_[static_cast<size_t>(v)] + i)];
  }
  // The next half-edge of the face on the left of h: at h's target, the outgoing half-edge just
  // clockwise of h's twin.
  int next(int h) const {
    const int twin = h ^ 1;
    const int v = origin(twin);
    const int d = degree(v);
    return out(v, (rank_[static_cast<size_t>(twin)] + d - 1) % d);
  }

 private:
  const Domain& domain_;
  std::vector<int> segments_;  // kept segment k -> domain segment id
  std::vector<int> origin_;
  std::vector<int> outStart_;
  std::vector<int> outEdges_;
  std::vector<int> rank_;  // position of a half-edge among its origin's outgoing ones
};

// Finds what a vertical ray shot downwards from a point meets first.
class RayShooter {
 public:
  explicit RayShooter(const HalfEdgeGraph& graph) : graph_(graph) {
    std::vector<SegmentQuadtree::Ends> ends;
    ends.reserve(static_cast<size_t>(graph.numSegments()));
    for (int k = 0; k < graph.numSegments(); ++k)
      ends.emplace_back(graph.position(graph.origin(2 * k)), graph.position(graph.target(2 * k)));
    tree_ = SegmentQuadtree(std::move(ends));
  }

  // True if p lies on a segment of the graph (ends included).
  bool onSegment(const Vec2& p) const {
    for (int k : tree_.near(p)) {
      const SegmentQuadtree::Ends& e = tree_.segment(k);
      if (pointOnSegment(e.first, e.second, p)) return true;
    }
    return false;
  }

  // The half-edge whose left face holds the points just above the first hit below p, or -1 if
  // the ray meets nothing. p must not lie on a segment, except as the lowest vertex of its
  // connected part (whose own segments the ray then cannot meet).
  int halfEdgeBelow(const Vec2& p) const {
    Candidate best;
    tree_.walkDown(p, [&](std::span<const int> items, double& floor) {
      for (int k : items) {
        const SegmentQuadtree::Ends& e = tree_.segment(k);
        for (int end = 0; end < 2; ++end) {
          const Vec2& w = end == 0 ? e.first : e.second;
          if (w.x() == p.x() && w.y() < p.y()) consider(Candidate::vertexHit(k, end, w), best);
        }
        const bool leftFirst = e.first.x() < e.second.x();
        const Vec2& l = leftFirst ? e.first : e.second;
        const Vec2& r = leftFirst ? e.second : e.first;
        if (l.x() < p.x() && p.x() < r.x() && orient2d(l, r, p) > 0)
          consider(Candidate::segmentHit(k, leftFirst, l, r), best);
      }
      // Exact and safe: anything higher than best meets the ray above best's lowest point.
      if (best.kind == Candidate::Vertex) floor = best.l.y();
      if (best.kind == Candidate::Segment) floor = std::min(best.l.y(), best.r.y());
    });
    switch (best.kind) {
      case Candidate::None:
        return -1;
      case Candidate::Segment:
        // The half-edge running in +x direction has the upper side on its left.
        return 2 * best.segment + (best.leftFirst ? 0 : 1);
      case Candidate::Vertex:
        return halfEdgeBelowUpAt(graph_.origin(2 * best.segment + best.end));
    }
    return -1;
  }

 private:
  struct Candidate {
    enum Kind { None, Vertex, Segment } kind = None;
    int segment = -1;  // kept segment index
    int end = 0;       // Vertex: which end of the segment
    bool leftFirst = false;
    Vec2 l{0, 0}, r{0, 0};  // Vertex: l is the point; Segment: the ends, left to right

    static Candidate vertexHit(int k, int end, const Vec2& w) {
      Candidate c;
      c.kind = Vertex;
      c.segment = k;
      c.end = end;
      c.l = w;
      return c;
    }
    static Candidate segmentHit(int k, bool leftFirst, const Vec2& l, const Vec2& r) {
      Candidate c;
      c.kind = Segment;
      c.segment = k;
      c.leftFirst = leftFirst;
      c.l = l;
      c.r = r;
      return c;
    }
  };

  // Exact: is c strictly higher than d where both meet the ray? Segments do not cross (the
  // domain is valid), so one comparison at a point of their common x-range decides.
  static bool higher(const Candidate& c, const Candidate& d) {
    if (d.kind == Candidate::None) return true;
    if (c.kind == Candidate::Vertex && d.kind == Candidate::Vertex) return c.l.y() > d.l.y();
    if (c.kind == Candidate::Vertex) return orient2d(d.l, d.r, c.l) > 0;
    if (d.kind == Candidate::Vertex) return orient2d(c.l, c.r, d.l) < 0;
    int side;  // > 0 when d is above c
    if (d.l.x() >= c.l.x())
      side = sign(orient2d(c.l, c.r, d.l));
    else
      side = -sign(orient2d(d.l, d.r, c.l));
    if (side == 0) {  // a shared left end: compare at the right ends
      if (d.r.x() <= c.r.x())
        side = sign(orient2d(c.l, c.r, d.r));
      else
        side = -sign(orient2d(d.l, d.r, c.r));
    }
    return side < 0;
  }

  static void consider(const Candidate& c, Candidate& best) {
    if (higher(c, best)) best = c;
  }

  // At vertex w, the outgoing half-edge whose left wedge contains the upward direction: the last
  // one below 90 degrees, or the last of all when none is.
  int halfEdgeBelowUpAt(int w) const {
    const Vec2& o = graph_.position(w);
    const int d = graph_.degree(w);
    int chosen = graph_.out(w, d - 1);
    for (int i = 0; i < d; ++i) {
      const int h = graph_.out(w, i);
      const Vec2& q = graph_.position(graph_.target(h));
      if (q.x() > o.x() && q.y() >= o.y())
        chosen = h;
      else
        break;
    }
    return chosen;
  }

  const HalfEdgeGraph& graph_;
  SegmentQuadtree tree_;
};

int findRoot(std::vector<int>& parent, int v) {
  while (parent[static_cast<size_t>(v)] != v) {
    parent[static_cast<size_t>(v)] = parent[static_cast<size_t>(parent[static_cast<size_t>(v)])];
    v = parent[static_cast<size_t>(v)];
  }
  return v;
}

}  // namespace

DomainTopology analyseTopology(const Domain& domain) {
  DomainTopology topo;
  const HalfEdgeGraph graph(domain);
  const int numHalfEdges = graph.numHalfEdges();
  const int numVertices = static_cast<int>(domain.vertices.size());

  // Face boundary cycles.
  std::vector<int> cycleOf(static_cast<size_t>(numHalfEdges), -1);
  std::vector<int> cycleStart;
  std::vector<double> cycleArea;
  for (int h = 0; h < numHalfEdges; ++h) {
    if (cycleOf[static_cast<size_t>(h)] >= 0) continue;
    const int c = static_cast<int>(cycleStart.size());
    cycleStart.push_back(h);
    const Vec2& reference = graph.position(graph.origin(h));
    double twiceArea = 0;
    int e = h;
    do {
      cycleOf[static_cast<size_t>(e)] = c;
      twiceArea +=
          cross(reference, graph.position(graph.origin(e)), graph.position(graph.target(e)));
      e = graph.next(e);
    } while (e != h);
    cycleArea.push_back(0.5 * twiceArea);
  }
  const int numCycles = static_cast<int>(cycleStart.size());

  // Connected parts of the graph and the lowest vertex of each. The cycle through the last
  // outgoing half-edge (counter-clockwise) of that vertex runs along the part's outside: every
  // other cycle of the part bounds a face of its own.
  std::vector<int> parent(static_cast<size_t>(numVertices));
  std::iota(parent.begin(), parent.end(), 0);
  for (int k = 0; k < graph.numSegments(); ++k) {
    const int a = findRoot(parent, graph.origin(2 * k)), b = findRoot(parent, graph.target(2 * k));
    if (a != b) parent[static_cast<size_t>(a)] = b;
  }
  std::vector<int> lowest(static_cast<size_t>(numVertices), -1);  // per root
  for (int v = 0; v < numVertices; ++v) {
    if (graph.degree(v) == 0) continue;
    int& low = lowest[static_cast<size_t>(findRoot(parent, v))];
    if (low < 0 || lowerThan(graph.position(v), graph.position(low))) low = v;
  }
  std::vector<int> partLowest;
  for (int v = 0; v < numVertices; ++v)
    if (graph.degree(v) > 0 && findRoot(parent, v) == v)
      partLowest.push_back(lowest[static_cast<size_t>(v)]);
  std::sort(partLowest.begin(), partLowest.end(),
            [&](int u, int v) { return lowerThan(graph.position(u), graph.position(v)); });

  std::vector<bool> outerCycle(static_cast<size_t>(numCycles), false);
  for (int v : partLowest)
    outerCycle[static_cast<size_t>(
        cycleOf[static_cast<size_t>(graph.out(v, graph.degree(v) - 1))])] = true;
  std::vector<int> faceOfCycle(static_cast<size_t>(numCycles), -1);
  int numFaces = 1;
  for (int c = 0; c < numCycles; ++c)
    if (!outerCycle[static_cast<size_t>(c)]) faceOfCycle[static_cast<size_t>(c)] = numFaces++;

  // Each part lies in the face found by shooting a ray down from its lowest vertex. What the
  // ray meets is strictly lower, so in increasing height every answer is already known.
  const RayShooter shooter(graph);
  auto faceOfHalfEdge = [&](int h) {
    if (h < 0) return 0;
    return std::max(0, faceOfCycle[static_cast<size_t>(cycleOf[static_cast<size_t>(h)])]);
  };
  for (int v : partLowest) {
    const int outer = cycleOf[static_cast<size_t>(graph.out(v, graph.degree(v) - 1))];
    faceOfCycle[static_cast<size_t>(outer)] =
        faceOfHalfEdge(shooter.halfEdgeBelow(graph.position(v)));
  }
  auto locate = [&](const Vec2& p) {
    if (!finite(p) || shooter.onSegment(p)) return -1;
    return faceOfHalfEdge(shooter.halfEdgeBelow(p));
  };

  topo.faceArea.assign(static_cast<size_t>(numFaces), 0.0);
  for (int c = 0; c < numCycles; ++c) {
    const int f = faceOfCycle[static_cast<size_t>(c)];
    if (f > 0) topo.faceArea[static_cast<size_t>(f)] += cycleArea[static_cast<size_t>(c)];
  }

  std::vector<bool> holed(static_cast<size_t>(numFaces), false);
  for (const Vec2& hole : domain.holes) {
    const int f = locate(hole);
    topo.holeFaces.push_back(f);
    if (f >= 0) holed[static_cast<size_t>(f)] = true;
  }
  topo.faceMeshed.assign(static_cast<size_t>(numFaces), false);
  for (int f = 1; f < numFaces; ++f)
    topo.faceMeshed[static_cast<size_t>(f)] = !holed[static_cast<size_t>(f)];

  topo.faceAttribute.assign(static_cast<size_t>(numFaces), 0.0);
  topo.faceMaxArea.assign(static_cast<size_t>(numFaces), -1.0);
  for (const Region& region : domain.regions) {
    const int f = locate(region.point);
    topo.regionFaces.push_back(f);
    if (f < 0) continue;
    topo.faceAttribute[static_cast<size_t>(f)] = region.attribute;
    topo.faceMaxArea[static_cast<size_t>(f)] = region.maxArea;
  }

  for (int c = 0; c < numCycles; ++c) {
    const int f = faceOfCycle[static_cast<size_t>(c)];
    if (!topo.faceMeshed[static_cast<size_t>(f)]) continue;
    const int start = cycleStart[static_cast<size_t>(c)];
    int e = start;
    do {
      topo.boundaryEdges.push_back({{graph.origin(e), graph.target(e)}, graph.segmentId(e / 2), f});
      e = graph.next(e);
    } while (e != start);
  }

  topo.segmentFaces.assign(domain.segments.size(), {-1, -1});
  for (int k = 0; k < graph.numSegments(); ++k)
    topo.segmentFaces[static_cast<size_t>(graph.segmentId(k))] = {faceOfHalfEdge(2 * k),
                                                                  faceOfHalfEdge(2 * k + 1)};

  for (int v = 0; v < numVertices; ++v) {
    if (graph.degree(v) > 0) continue;
    const int f = locate(domain.point(v));
    if (f >= 0 && topo.faceMeshed[static_cast<size_t>(f)]) topo.isolatedVertices.push_back(v);
  }

  for (int f = 1; f < numFaces; ++f)
    if (topo.faceMeshed[static_cast<size_t>(f)])
      topo.meshedArea += topo.faceArea[static_cast<size_t>(f)];
  return topo;
}

}  // namespace fm
