#include "core/domain/loops.h"

#include <algorithm>
#include <numeric>
#include <utility>

#include "core/domain/domain_topology.h"

namespace fm {

std::vector<SegmentChain> extractChains(const Domain& domain) {
  const int numVertices = static_cast<int>(domain.vertices.size());
  const int numSegments = static_cast<int>(domain.segments.size());
  auto usable = [&](const Segment& s) {
    return s.a >= 0 && s.b >= 0 && s.a < numVertices && s.b < numVertices && s.a != s.b;
  };
  // Vertex -> incident segments.
  std::vector<int> start(static_cast<size_t>(numVertices) + 1, 0);
  for (const Segment& s : domain.segments) {
    if (!usable(s)) continue;
    ++start[static_cast<size_t>(s.a) + 1];
    ++start[static_cast<size_t>(s.b) + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int> incident(static_cast<size_t>(start.back()));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int s = 0; s < numSegments; ++s) {
    const Segment& seg = domain.segments[static_cast<size_t>(s)];
    if (!usable(seg)) continue;
    incident[static_cast<size_t>(fill[static_cast<size_t>(seg.a)]++)] = s;
    incident[static_cast<size_t>(fill[static_cast<size_t>(seg.b)]++)] = s;
  }
  auto degree = [&](int v) {
    return start[static_cast<size_t>(v) + 1] - start[static_cast<size_t>(v)];
  };
  auto other = [&](int s, int v) {
    const Segment& seg = domain.segments[static_cast<size_t>(s)];
    return seg.a == v ? seg.b : seg.a;
  };

  std::vector<bool> used(static_cast<size_t>(numSegments), false);
  // Walks from vertex v along segment s through degree-2 vertices until a vertex of another
  // degree, or back to the start.
  auto walk = [&](int v, int s, SegmentChain& chain) {
    const int first = v;
    while (true) {
      used[static_cast<size_t>(s)] = true;
      chain.vertices.push_back(v);
      chain.segments.push_back(s);
      v = other(s, v);
      if (v == first) {  // round a loop, possibly one hanging from a branch vertex
        chain.closed = true;
        return;
      }
      if (degree(v) != 2) break;
      const int i = start[static_cast<size_t>(v)];
      const int next = incident[static_cast<size_t>(i)] == s ? incident[static_cast<size_t>(i) + 1]
                                                             : incident[static_cast<size_t>(i)];
      if (used[static_cast<size_t>(next)]) break;
      s = next;
    }
    chain.vertices.push_back(v);
  };

  std::vector<SegmentChain> chains;
  for (int s = 0; s < numSegments; ++s) {
    const Segment& seg = domain.segments[static_cast<size_t>(s)];
    if (!usable(seg) || used[static_cast<size_t>(s)]) continue;
    // Go back along degree-2 vertices to the chain's start (a vertex of another degree), or
    // find that the chain is closed.
    int v = seg.a, at = s;
    bool closed = false;
    while (degree(v) == 2) {
      const int i = start[static_cast<size_t>(v)];
      const int previous = incident[static_cast<size_t>(i)] == at
                               ? incident[static_cast<size_t>(i) + 1]
                               : incident[static_cast<size_t>(i)];
      if (previous == s) {
        closed = true;
        break;
      }
      at = previous;
      v = other(at, v);
    }
    SegmentChain chain;
    if (closed)
      walk(seg.a, s, chain);
    else
      walk(v, at, chain);
    chains.push_back(std::move(chain));
  }
  return chains;
}

double signedArea(const Domain& domain, const SegmentChain& chain) {
  if (!chain.closed || chain.vertices.empty()) return 0.0;
  const Vec2& reference = domain.point(chain.vertices.front());
  double twice = 0;
  for (size_t i = 0; i < chain.vertices.size(); ++i)
    twice += cross(reference, domain.point(chain.vertices[i]),
                   domain.point(chain.vertices[(i + 1) % chain.vertices.size()]));
  return 0.5 * twice;
}

int orientBoundary(Domain& domain) {
  const DomainTopology topo = analyseTopology(domain);
  int reversed = 0;
  for (size_t s = 0; s < domain.segments.size(); ++s) {
    const auto [left, right] = topo.segmentFaces[s];
    if (left < 0) continue;
    const bool meshedLeft = topo.faceMeshed[static_cast<size_t>(left)];
    const bool meshedRight = topo.faceMeshed[static_cast<size_t>(right)];
    if (meshedRight && !meshedLeft) {
      std::swap(domain.segments[s].a, domain.segments[s].b);
      ++reversed;
    }
  }
  return reversed;
}

bool insidePolygon(const std::vector<Vec2>& polygon, const Vec2& p) {
  bool inside = false;
  const size_t n = polygon.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 &a = polygon[i], &b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
  }
  return inside;
}

Vec2 pointInsideLoop(const std::vector<Vec2>& loop, const std::vector<std::vector<Vec2>>& inner) {
  std::vector<double> heights;
  for (const Vec2& p : loop) heights.push_back(p.y());
  std::sort(heights.begin(), heights.end());
  heights.erase(std::unique(heights.begin(), heights.end()), heights.end());
  if (heights.size() < 2) return loop.empty() ? Vec2(0, 0) : loop.front();
  const size_t mid = heights.size() / 2;
  const double y = 0.5 * (heights[mid - 1] + heights[mid]);
  // The leftmost crossing enters the loop (the inner polygons lie inside it), and the next one,
  // of any polygon, ends a stretch inside the loop and outside every inner polygon.
  std::vector<double> xs;
  auto crossings = [&](const std::vector<Vec2>& polygon) {
    const size_t n = polygon.size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2 &p = polygon[i], &q = polygon[(i + 1) % n];
      if ((p.y() > y) != (q.y() > y))
        xs.push_back(p.x() + (y - p.y()) * (q.x() - p.x()) / (q.y() - p.y()));
    }
  };
  crossings(loop);
  for (const std::vector<Vec2>& polygon : inner) crossings(polygon);
  std::sort(xs.begin(), xs.end());
  return xs.size() >= 2 ? Vec2(0.5 * (xs[0] + xs[1]), y) : loop.front();
}

}  // namespace fm
