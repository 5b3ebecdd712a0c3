#include "ui/editor/domain_edits.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/domain/loops.h"
#include "core/domain/resample.h"

namespace fm::ui {

namespace {

using Incidence = std::vector<std::vector<int>>;  // vertex -> segment ids

Incidence incidence(const Domain& domain, const std::vector<bool>& segmentAlive) {
  Incidence inc(domain.vertices.size());
  for (size_t s = 0; s < domain.segments.size(); ++s) {
    if (!segmentAlive[s]) continue;
    const Segment& seg = domain.segments[s];
    if (seg.a < 0 || seg.b < 0 || seg.a >= static_cast<int>(inc.size()) ||
        seg.b >= static_cast<int>(inc.size()))
      continue;
    inc[static_cast<size_t>(seg.a)].push_back(static_cast<int>(s));
    if (seg.b != seg.a) inc[static_cast<size_t>(seg.b)].push_back(static_cast<int>(s));
  }
  return inc;
}

int otherEnd(const Segment& s, int v) {
  return s.a == v ? s.b : s.a;
}

// Drops dead vertices, segments and holes and renumbers what is left.
Domain compacted(const Domain& domain, const std::vector<bool>& vertexAlive,
                 const std::vector<bool>& segmentAlive, const std::vector<bool>& holeAlive) {
  Domain out;
  std::vector<int> newId(domain.vertices.size(), -1);
  for (size_t v = 0; v < domain.vertices.size(); ++v) {
    if (!vertexAlive[v]) continue;
    newId[v] = static_cast<int>(out.vertices.size());
    out.vertices.push_back(domain.vertices[v]);
  }
  for (size_t s = 0; s < domain.segments.size(); ++s) {
    if (!segmentAlive[s]) continue;
    const Segment& seg = domain.segments[s];
    const int a = seg.a >= 0 && seg.a < static_cast<int>(newId.size()) ? newId[seg.a] : -1;
    const int b = seg.b >= 0 && seg.b < static_cast<int>(newId.size()) ? newId[seg.b] : -1;
    if (a < 0 || b < 0) continue;
    out.segments.push_back({a, b, seg.marker});
  }
  for (size_t h = 0; h < domain.holes.size(); ++h)
    if (holeAlive[h]) out.holes.push_back(domain.holes[h]);
  out.regions = domain.regions;
  return out;
}

bool validVertex(const Domain& d, int v) {
  return v >= 0 && v < static_cast<int>(d.vertices.size());
}
bool validSegment(const Domain& d, int s) {
  return s >= 0 && s < static_cast<int>(d.segments.size());
}

// The connected component of the segment graph through the seeds.
void collectComponent(const Domain& domain, const Incidence& inc, int seed,
                      std::vector<bool>& vertexIn, std::vector<bool>& segmentIn) {
  std::vector<int> stack{seed};
  vertexIn[static_cast<size_t>(seed)] = true;
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    for (int s : inc[static_cast<size_t>(v)]) {
      segmentIn[static_cast<size_t>(s)] = true;
      const int w = otherEnd(domain.segments[static_cast<size_t>(s)], v);
      if (!vertexIn[static_cast<size_t>(w)]) {
        vertexIn[static_cast<size_t>(w)] = true;
        stack.push_back(w);
      }
    }
  }
}

}  // namespace

double polygonSignedArea(const std::vector<Vec2>& polygon) {
  double twice = 0.0;
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % n];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * twice;
}

bool insidePolygon(const std::vector<Vec2>& polygon, const Vec2& p) {
  bool inside = false;
  const size_t n = polygon.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

Vec2 interiorPoint(const std::vector<Vec2>& polygon) {
  if (polygon.empty()) return {0, 0};
  double ymin = polygon[0].y(), ymax = polygon[0].y();
  for (const Vec2& p : polygon) {
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  // The middle of the widest inside stretch over a few horizontal scan lines.
  Vec2 best = polygon[0];
  double bestWidth = -1.0;
  const size_t n = polygon.size();
  for (double f : {0.5, 0.37, 0.63, 0.25, 0.75, 0.13, 0.87}) {
    const double y = ymin + f * (ymax - ymin);
    std::vector<double> xs;
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
      const Vec2& a = polygon[i];
      const Vec2& b = polygon[j];
      if ((a.y() > y) != (b.y() > y))
        xs.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      const double width = xs[k + 1] - xs[k];
      if (width > bestWidth) {
        bestWidth = width;
        best = Vec2(0.5 * (xs[k] + xs[k + 1]), y);
      }
    }
  }
  return best;
}

Domain withChain(const Domain& domain, const std::vector<DrawnPoint>& drawn, ChainKind kind,
                 int marker) {
  Domain out = domain;
  std::vector<DrawnPoint> points;
  for (const DrawnPoint& p : drawn) {
    const DrawnPoint resolved = validVertex(domain, p.vertex)
                                    ? DrawnPoint{domain.point(p.vertex), p.vertex}
                                    : DrawnPoint{p.position, -1};
    if (!points.empty()) {
      const DrawnPoint& last = points.back();
      const bool same = (resolved.vertex >= 0 && resolved.vertex == last.vertex) ||
                        resolved.position == last.position;
      if (same) continue;
    }
    points.push_back(resolved);
  }
  const bool closed = kind != ChainKind::Constraint;
  if (closed && points.size() > 1) {
    const DrawnPoint& first = points.front();
    const DrawnPoint& last = points.back();
    if ((last.vertex >= 0 && last.vertex == first.vertex) || last.position == first.position)
      points.pop_back();
  }
  if (points.size() < (closed ? 3u : 2u)) return out;

  std::vector<Vec2> polygon;
  for (const DrawnPoint& p : points) polygon.push_back(p.position);
  if (closed) {
    const double area = polygonSignedArea(polygon);
    const bool wantCcw = kind == ChainKind::OuterLoop;
    if ((area > 0) != wantCcw) {
      std::reverse(points.begin(), points.end());
      std::reverse(polygon.begin(), polygon.end());
    }
  }
  std::vector<int> ids;
  for (const DrawnPoint& p : points)
    ids.push_back(p.vertex >= 0 ? p.vertex : out.addVertex(p.position, 0.0, marker));
  const size_t n = ids.size();
  const size_t segmentCount = closed ? n : n - 1;
  for (size_t i = 0; i < segmentCount; ++i) out.addSegment(ids[i], ids[(i + 1) % n], marker);
  if (kind == ChainKind::HoleLoop) out.holes.push_back(interiorPoint(polygon));
  return out;
}

Domain withVertexOnSegment(const Domain& domain, int segment, const Vec2& point) {
  if (!validSegment(domain, segment)) return domain;
  Domain out = domain;
  const Segment seg = out.segments[static_cast<size_t>(segment)];
  const Vec2 a = out.point(seg.a);
  const Vec2 b = out.point(seg.b);
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0 ? (point - a).dot(ab) / len2 : 0.5;
  t = std::clamp(t, 0.0, 1.0);
  const int v = out.addVertex(a + t * ab, 0.0, seg.marker);
  out.segments[static_cast<size_t>(segment)].b = v;
  out.addSegment(v, seg.b, seg.marker);
  return out;
}

Domain withoutItems(const Domain& domain, const std::vector<int>& vertices,
                    const std::vector<int>& segments, const std::vector<int>& holes) {
  Domain work = domain;
  std::vector<bool> vertexAlive(work.vertices.size(), true);
  std::vector<bool> segmentAlive(work.segments.size(), true);
  std::vector<bool> holeAlive(work.holes.size(), true);
  for (int s : segments)
    if (validSegment(work, s)) segmentAlive[static_cast<size_t>(s)] = false;
  for (int h : holes)
    if (h >= 0 && h < static_cast<int>(work.holes.size()))
      holeAlive[static_cast<size_t>(h)] = false;

  Incidence inc = incidence(work, segmentAlive);
  auto liveIncident = [&](int v) {
    std::vector<int> out;
    for (int s : inc[static_cast<size_t>(v)])
      if (segmentAlive[static_cast<size_t>(s)]) out.push_back(s);
    return out;
  };
  auto connected = [&](int a, int b) {
    for (int s : liveIncident(a))
      if (otherEnd(work.segments[static_cast<size_t>(s)], a) == b) return true;
    return false;
  };
  for (int v : vertices) {
    if (!validVertex(work, v) || !vertexAlive[static_cast<size_t>(v)]) continue;
    vertexAlive[static_cast<size_t>(v)] = false;
    const std::vector<int> around = liveIncident(v);
    for (int s : around) segmentAlive[static_cast<size_t>(s)] = false;
    if (around.size() != 2) continue;
    const Segment& s0 = work.segments[static_cast<size_t>(around[0])];
    const Segment& s1 = work.segments[static_cast<size_t>(around[1])];
    const int a = otherEnd(s0, v);
    const int b = otherEnd(s1, v);
    if (a == b || a == v || b == v || connected(a, b)) continue;
    // Keep the chain's direction: a -> v -> b becomes a -> b.
    const bool forward = s0.b == v;
    const int marker = s0.marker;
    const int bridge = forward ? work.addSegment(a, b, marker) : work.addSegment(b, a, marker);
    segmentAlive.push_back(true);
    inc[static_cast<size_t>(a)].push_back(bridge);
    inc[static_cast<size_t>(b)].push_back(bridge);
  }
  return compacted(work, vertexAlive, segmentAlive, holeAlive);
}

Domain withoutChains(const Domain& domain, const std::vector<int>& vertices,
                     const std::vector<int>& segments) {
  std::vector<bool> all(domain.segments.size(), true);
  const Incidence inc = incidence(domain, all);
  std::vector<bool> vertexIn(domain.vertices.size(), false);
  std::vector<bool> segmentIn(domain.segments.size(), false);
  for (int v : vertices)
    if (validVertex(domain, v) && !vertexIn[static_cast<size_t>(v)])
      collectComponent(domain, inc, v, vertexIn, segmentIn);
  for (int s : segments) {
    if (!validSegment(domain, s)) continue;
    const int v = domain.segments[static_cast<size_t>(s)].a;
    if (validVertex(domain, v) && !vertexIn[static_cast<size_t>(v)])
      collectComponent(domain, inc, v, vertexIn, segmentIn);
  }
  // Hole points inside a removed closed loop go with it.
  std::vector<bool> holeAlive(domain.holes.size(), true);
  for (const SegmentChain& chain : extractChains(domain)) {
    if (!chain.closed || !segmentIn[static_cast<size_t>(chain.segments.front())]) continue;
    std::vector<Vec2> polygon;
    for (int v : chain.vertices) polygon.push_back(domain.point(v));
    for (size_t h = 0; h < domain.holes.size(); ++h)
      if (insidePolygon(polygon, domain.holes[h])) holeAlive[h] = false;
  }
  std::vector<bool> vertexAlive(domain.vertices.size());
  std::vector<bool> segmentAlive(domain.segments.size());
  for (size_t v = 0; v < vertexIn.size(); ++v) vertexAlive[v] = !vertexIn[v];
  for (size_t s = 0; s < segmentIn.size(); ++s) segmentAlive[s] = !segmentIn[s];
  return compacted(domain, vertexAlive, segmentAlive, holeAlive);
}

Domain withSegmentMarker(const Domain& domain, const std::vector<int>& segments, int marker) {
  Domain out = domain;
  for (int s : segments)
    if (validSegment(out, s)) out.segments[static_cast<size_t>(s)].marker = marker;
  return out;
}

std::vector<int> chainsTouching(const Domain& domain, const std::vector<int>& vertices,
                                const std::vector<int>& segments) {
  std::vector<bool> wanted(domain.segments.size(), false);
  for (int s : segments)
    if (validSegment(domain, s)) wanted[static_cast<size_t>(s)] = true;
  std::vector<bool> all(domain.segments.size(), true);
  const Incidence inc = incidence(domain, all);
  for (int v : vertices)
    if (validVertex(domain, v))
      for (int s : inc[static_cast<size_t>(v)]) wanted[static_cast<size_t>(s)] = true;
  std::vector<int> touched;
  const std::vector<SegmentChain> chains = extractChains(domain);
  for (size_t c = 0; c < chains.size(); ++c)
    if (std::any_of(chains[c].segments.begin(), chains[c].segments.end(),
                    [&](int s) { return wanted[static_cast<size_t>(s)]; }))
      touched.push_back(static_cast<int>(c));
  return touched;
}

Domain withResampledChains(const Domain& domain, const std::vector<int>& vertices,
                           const std::vector<int>& segments, double spacing,
                           double cornerAngleDegrees) {
  // Each chain is found again after the others were resampled by the ends of one of its
  // segments: resampling one chain renumbers the rest but leaves their points where they were.
  std::vector<std::pair<Vec2, Vec2>> keys;
  const std::vector<SegmentChain> chains = extractChains(domain);
  for (int c : chainsTouching(domain, vertices, segments)) {
    const SegmentChain& chain = chains[static_cast<size_t>(c)];
    const Segment& first = domain.segments[static_cast<size_t>(chain.segments.front())];
    keys.emplace_back(domain.point(first.a), domain.point(first.b));
  }
  Domain out = domain;
  for (const auto& [p, q] : keys) {
    int found = -1;
    for (int s = 0; s < static_cast<int>(out.segments.size()) && found < 0; ++s) {
      const Segment& seg = out.segments[static_cast<size_t>(s)];
      if (!validSegment(out, s) || !validVertex(out, seg.a) || !validVertex(out, seg.b)) continue;
      const Vec2& a = out.point(seg.a);
      const Vec2& b = out.point(seg.b);
      if ((a == p && b == q) || (a == q && b == p)) found = s;
    }
    if (found >= 0) out = resampleChain(out, found, spacing, cornerAngleDegrees);
  }
  return out;
}

}  // namespace fm::ui
