#include "core/improve/vertex_mobility.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>

#include "core/mesh/edge_key.h"

namespace fm {

namespace {

// Boundary edges without a segment get this marker, so two of them can still form a straight run.
constexpr int kNoMarker = INT_MIN;

// Near-collinear, with v between p and q. A tolerance, not an exact test: boundary points
// resampled along a straight segment are collinear only up to rounding.
bool straightThrough(const Vec2& p, const Vec2& v, const Vec2& q) {
  const Vec2 u = p - v, w = q - v;
  const double lengths = u.norm() * w.norm();
  return lengths > 0 && u.dot(w) < 0 && std::abs(u.x() * w.y() - u.y() * w.x()) <= 1e-10 * lengths;
}

// True when the triangles around v form one closed fan (walked through the neighbour table).
bool closedSingleFan(const TriMesh& mesh, int v, int firstTriangle, int triangleCount) {
  int t = firstTriangle, steps = 0;
  do {
    const Triangle& tri = mesh.triangle(t);
    const int k = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
    t = mesh.neighbours[static_cast<size_t>(t)][static_cast<size_t>((k + 1) % 3)];
    ++steps;
  } while (t >= 0 && t != firstTriangle && steps <= triangleCount);
  return t == firstTriangle && steps == triangleCount;
}

}  // namespace

std::string_view boundaryModeName(BoundaryMode mode) {
  return mode == BoundaryMode::Fixed ? "fixed" : "slide";
}

std::optional<BoundaryMode> parseBoundaryMode(std::string_view name) {
  for (BoundaryMode m : {BoundaryMode::Fixed, BoundaryMode::Slide})
    if (boundaryModeName(m) == name) return m;
  return std::nullopt;
}

VertexMobility::VertexMobility(const TriMesh& mesh, BoundaryMode mode) {
  const size_t n = static_cast<size_t>(mesh.numPoints());
  kinds_.assign(n, Kind::Free);
  lineIndex_.assign(n, -1);

  std::vector<std::pair<std::uint64_t, int>> segmentMarkers;
  segmentMarkers.reserve(mesh.segments.size());
  std::vector<int> segmentEnds(n, 0);
  for (const Segment& s : mesh.segments) {
    segmentMarkers.push_back({undirectedEdgeKey(s.a, s.b), s.marker});
    ++segmentEnds[static_cast<size_t>(s.a)];
    ++segmentEnds[static_cast<size_t>(s.b)];
  }
  std::sort(segmentMarkers.begin(), segmentMarkers.end());
  auto markerOf = [&](int a, int b) {
    auto it = std::lower_bound(segmentMarkers.begin(), segmentMarkers.end(),
                               std::make_pair(undirectedEdgeKey(a, b), INT_MIN));
    return it != segmentMarkers.end() && it->first == undirectedEdgeKey(a, b) ? it->second
                                                                              : kNoMarker;
  };

  // Boundary edges per vertex (each undirected edge once): their count and the first two.
  struct BoundaryEnds {
    int count = 0;
    std::array<int, 2> other{-1, -1};
  };
  std::vector<BoundaryEnds> ends(n);
  std::vector<int> firstTriangle(n, -1), triangleCount(n, 0);
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Triangle& tri = mesh.triangle(t);
    for (int i = 0; i < 3; ++i) {
      const size_t v = static_cast<size_t>(tri[i]);
      if (firstTriangle[v] < 0) firstTriangle[v] = t;
      ++triangleCount[v];
      const int across = mesh.neighbours[static_cast<size_t>(t)][static_cast<size_t>(i)];
      if (across >= 0 && !mesh.isConstrained(t, i)) continue;
      if (across >= 0 && across < t) continue;  // an interior constraint, seen from its other side
      const int a = tri[(i + 1) % 3], b = tri[(i + 2) % 3];
      for (auto [p, q] : {std::pair{a, b}, std::pair{b, a}}) {
        BoundaryEnds& e = ends[static_cast<size_t>(p)];
        if (e.count < 2) e.other[static_cast<size_t>(e.count)] = q;
        ++e.count;
      }
    }
  }

  for (size_t v = 0; v < n; ++v) {
    const int vertex = static_cast<int>(v);
    if (firstTriangle[v] < 0) {
      kinds_[v] = Kind::Fixed;  // on no triangle: nothing to smooth against
      continue;
    }
    const BoundaryEnds& e = ends[v];
    if (e.count == 0 && segmentEnds[v] == 0) {
      if (!closedSingleFan(mesh, vertex, firstTriangle[v], triangleCount[v]))
        kinds_[v] = Kind::Fixed;
      continue;
    }
    kinds_[v] = Kind::Fixed;
    if (mode != BoundaryMode::Slide || e.count != 2 || segmentEnds[v] > 2) continue;
    const int p = e.other[0], q = e.other[1];
    const int markerP = markerOf(vertex, p), markerQ = markerOf(vertex, q);
    // Every segment at v must be one of its two boundary edges, and both must carry one marker.
    const int segmentsSeen = (markerP != kNoMarker) + (markerQ != kNoMarker);
    if (segmentsSeen != segmentEnds[v] || markerP != markerQ) continue;
    if (!straightThrough(mesh.point(p), mesh.point(vertex), mesh.point(q))) continue;
    kinds_[v] = Kind::Sliding;
    lineIndex_[v] = static_cast<int>(lines_.size());
    lines_.push_back({mesh.point(vertex), (mesh.point(q) - mesh.point(p)).normalized(), p, q});
  }
}

Vec2 VertexMobility::projectOntoLine(int v, const Vec2& target,
                                     const std::vector<Vec2>& points) const {
  const SlideLine& l = line(v);
  const double lo = (points[static_cast<size_t>(l.before)] - l.origin).dot(l.direction);
  const double hi = (points[static_cast<size_t>(l.after)] - l.origin).dot(l.direction);
  if (!(hi > lo)) return points[static_cast<size_t>(v)];  // neighbours out of order: stay
  // Keep a small gap to each neighbour so the boundary edges never shrink to nothing.
  const double margin = 1e-3 * (hi - lo);
  const double s = std::clamp((target - l.origin).dot(l.direction), lo + margin, hi - margin);
  return l.origin + s * l.direction;
}

Vec2 VertexMobility::alongLine(int v, const Vec2& direction) const {
  const Vec2& u = line(v).direction;
  return direction.dot(u) * u;
}

}  // namespace fm
