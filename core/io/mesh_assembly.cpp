#include "core/io/mesh_assembly.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/geometry/predicates.h"
#include "core/io/format_error.h"
#include "core/mesh/edge_key.h"
#include "core/mesh/half_edge_buckets.h"

namespace fm {

namespace {

std::string pointText(const Vec2& p) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << p.x() << ", " << p.y() << ")";
  return out.str();
}

double crossZ(const Vec2& u, const Vec2& v) {
  return u.x() * v.y() - u.y() * v.x();
}

}  // namespace

void dropRepeatedSegments(std::vector<Segment>& segments, std::vector<int>* lines) {
  std::vector<std::pair<std::uint64_t, size_t>> order;
  order.reserve(segments.size());
  for (size_t i = 0; i < segments.size(); ++i)
    order.push_back({undirectedEdgeKey(segments[i].a, segments[i].b), i});
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<char> keep(segments.size(), 1);
  for (size_t i = 1; i < order.size(); ++i)
    if (order[i].first == order[i - 1].first) keep[order[i].second] = 0;
  size_t kept = 0;
  for (size_t i = 0; i < segments.size(); ++i) {
    if (!keep[i]) continue;
    segments[kept] = segments[i];
    if (lines && !lines->empty()) (*lines)[kept] = (*lines)[i];
    ++kept;
  }
  segments.resize(kept);
  if (lines && !lines->empty()) lines->resize(kept);
}

TriMesh assembleMesh(ElementLists& lists, const std::string& path) {
  return assembleMesh(lists, [&](const ElementError& e) {
    const std::vector<int>& lines = e.kind == ElementError::Kind::TriangleElement
                                        ? lists.triangleLines
                                    : e.kind == ElementError::Kind::LineElement ? lists.segmentLines
                                                                                : lists.pointLines;
    auto lineOf = [&](int i) {
      return i >= 0 && i < static_cast<int>(lines.size()) ? lines[static_cast<size_t>(i)] : 0;
    };
    const std::string file =
        e.kind == ElementError::Kind::LineElement && !lists.segmentsPath.empty()
            ? lists.segmentsPath
            : path;
    return FormatError(file, lineOf(e.index),
                       e.other < 0 ? e.problem
                                   : e.problem + " (the other is at line " +
                                         std::to_string(lineOf(e.other)) + ")");
  });
}

TriMesh assembleMesh(ElementLists& lists,
                     const std::function<FormatError(const ElementError&)>& locate) {
  const int numPoints = static_cast<int>(lists.points.size());
  using Kind = ElementError::Kind;
  auto fail = [&](Kind kind, size_t index, const std::string& problem, int other = -1) -> void {
    throw locate({kind, static_cast<int>(index), other, problem});
  };

  std::vector<int> newId(lists.points.size(), -1);
  for (size_t t = 0; t < lists.triangles.size(); ++t) {
    const Triangle& tri = lists.triangles[t];
    for (int v : tri)
      if (v < 0 || v >= numPoints) fail(Kind::TriangleElement, t, "triangle corner out of range");
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
      fail(Kind::TriangleElement, t, "triangle uses the same node twice");
    for (int v : tri) newId[static_cast<size_t>(v)] = 0;
  }

  TriMesh mesh;
  for (int v = 0; v < numPoints; ++v) {
    if (newId[static_cast<size_t>(v)] < 0) continue;
    newId[static_cast<size_t>(v)] = mesh.addPoint(lists.points[static_cast<size_t>(v)]);
  }
  auto mapped = [&](int v) { return v >= 0 && v < numPoints ? newId[static_cast<size_t>(v)] : -1; };

  mesh.triangles.reserve(lists.triangles.size());
  for (size_t t = 0; t < lists.triangles.size(); ++t) {
    Triangle tri = lists.triangles[t];
    for (int& v : tri) v = mapped(v);
    if (orient2d(mesh.point(tri[0]), mesh.point(tri[1]), mesh.point(tri[2])) < 0)
      std::swap(tri[1], tri[2]);
    mesh.addTriangle(tri[0], tri[1], tri[2], lists.triangleTags[t]);
  }

  for (size_t i = 0; i < lists.markedPoints.size(); ++i) {
    const int v = mapped(lists.markedPoints[i]);
    if (v < 0) fail(Kind::PointElement, i, "point element on a node that no triangle uses");
    lists.markedPoints[i] = v;
  }

  // At most two half-edges per edge, in opposite directions.
  const HalfEdgeBuckets buckets(mesh.triangles, mesh.numPoints());
  auto edgeText = [&](int h) {
    return pointText(mesh.point(buckets.from(h))) + "-" + pointText(mesh.point(buckets.to(h)));
  };
  std::vector<int> boundary;
  buckets.forEachEdge([&](std::span<const int> edge) {
    if (edge.size() > 2) {
      fail(Kind::TriangleElement, static_cast<size_t>(edge[2] / 3),
           "edge " + edgeText(edge[0]) + " is shared by more than two triangles", edge[0] / 3);
    }
    if (edge.size() == 2 && buckets.from(edge[1]) == buckets.from(edge[0])) {
      fail(Kind::TriangleElement, static_cast<size_t>(edge[1] / 3),
           "triangle overlaps another: both lie on the same side of edge " + edgeText(edge[0]),
           edge[0] / 3);
    }
    if (edge.size() == 1) boundary.push_back(edge[0]);
  });

  std::vector<std::uint64_t> segmentKeys;
  for (size_t s = 0; s < lists.segments.size(); ++s) {
    const Segment& seg = lists.segments[s];
    const int a = mapped(seg.a), b = mapped(seg.b);
    if (a < 0 || b < 0 || buckets.edge(a, b).empty())
      fail(Kind::LineElement, s, "segment is not an edge of the triangles");
    segmentKeys.push_back(undirectedEdgeKey(a, b));
    mesh.segments.push_back({a, b, seg.marker});
  }
  std::sort(segmentKeys.begin(), segmentKeys.end());
  // A line listed twice (say, in two physical groups) is one segment: the first marker wins.
  dropRepeatedSegments(mesh.segments);
  for (int h : boundary)
    if (!std::binary_search(segmentKeys.begin(), segmentKeys.end(),
                            undirectedEdgeKey(buckets.from(h), buckets.to(h))))
      mesh.segments.push_back({buckets.from(h), buckets.to(h), 0});

  mesh.buildAdjacency();
  return mesh;
}

Domain boundaryDomain(const TriMesh& input, const std::vector<int>& markedPoints,
                      const std::vector<int>& pointMarkers) {
  TriMesh adjacent;
  const TriMesh* meshPtr = &input;
  if (!input.hasAdjacency()) {
    adjacent = input;
    adjacent.buildAdjacency();
    meshPtr = &adjacent;
  }
  const TriMesh& mesh = *meshPtr;

  Domain domain;
  std::vector<int> vertexOf(mesh.points.size(), -1);
  std::vector<int> marker(mesh.points.size(), 0);
  for (size_t i = 0; i < markedPoints.size() && i < pointMarkers.size(); ++i)
    marker[static_cast<size_t>(markedPoints[i])] = pointMarkers[i];
  std::vector<char> used(mesh.points.size(), 0);
  for (const Segment& s : mesh.segments)
    used[static_cast<size_t>(s.a)] = used[static_cast<size_t>(s.b)] = 1;
  for (int v : markedPoints) used[static_cast<size_t>(v)] = 1;
  for (int v = 0; v < mesh.numPoints(); ++v)
    if (used[static_cast<size_t>(v)])
      vertexOf[static_cast<size_t>(v)] =
          domain.addVertex(mesh.point(v), 0.0, marker[static_cast<size_t>(v)]);
  for (const Segment& s : mesh.segments)
    domain.addSegment(vertexOf[static_cast<size_t>(s.a)], vertexOf[static_cast<size_t>(s.b)],
                      s.marker);

  // Trace the boundary loops with the mesh on their left. Where loops touch at a vertex, leave
  // it by the boundary edge that comes first counter-clockwise from the way we came in, so that
  // each loop encloses one face of the unmeshed side.
  struct Edge {
    int from;
    int to;
  };
  std::vector<Edge> edges;
  for (int t = 0; t < mesh.numTriangles(); ++t)
    for (int i = 0; i < 3; ++i)
      if (mesh.neighbours[static_cast<size_t>(t)][static_cast<size_t>(i)] == -1) {
        const Triangle& tri = mesh.triangle(t);
        edges.push_back(
            {tri[static_cast<size_t>((i + 1) % 3)], tri[static_cast<size_t>((i + 2) % 3)]});
      }
  std::vector<std::vector<int>> leaving(mesh.points.size());
  for (size_t e = 0; e < edges.size(); ++e)
    leaving[static_cast<size_t>(edges[e].from)].push_back(static_cast<int>(e));
  std::vector<char> visited(edges.size(), 0);
  std::vector<std::vector<Edge>> loops;
  for (size_t start = 0; start < edges.size(); ++start) {
    if (visited[start]) continue;
    std::vector<Edge> loop;
    size_t e = start;
    bool closed = false;
    while (!visited[e]) {
      visited[e] = 1;
      loop.push_back(edges[e]);
      const Vec2 back = mesh.point(edges[e].from) - mesh.point(edges[e].to);
      double bestTurn = std::numeric_limits<double>::infinity();
      int best = -1;
      for (int candidate : leaving[static_cast<size_t>(edges[e].to)]) {
        const Vec2 out = mesh.point(edges[static_cast<size_t>(candidate)].to) -
                         mesh.point(edges[static_cast<size_t>(candidate)].from);
        double turn = std::atan2(crossZ(back, out), back.dot(out));
        if (turn <= 0) turn += 2 * std::numbers::pi;
        if (turn < bestTurn) {
          bestTurn = turn;
          best = candidate;
        }
      }
      if (best < 0) break;
      e = static_cast<size_t>(best);
      closed = e == start;
    }
    if (closed) loops.push_back(std::move(loop));
  }

  for (const auto& loop : loops) {
    double twiceArea = 0;
    for (const Edge& e : loop) twiceArea += crossZ(mesh.point(e.from), mesh.point(e.to));
    if (twiceArea >= 0) continue;  // an outer boundary: the unmeshed side is unbounded
    // A hole: from the middle of its longest edge, go into the unmeshed side halfway to the
    // nearest boundary edge.
    const Edge* longest = &loop.front();
    for (const Edge& e : loop)
      if ((mesh.point(e.to) - mesh.point(e.from)).squaredNorm() >
          (mesh.point(longest->to) - mesh.point(longest->from)).squaredNorm())
        longest = &e;
    const Vec2 a = mesh.point(longest->from), b = mesh.point(longest->to);
    const Vec2 mid = 0.5 * (a + b);
    const double length = (b - a).norm();
    const Vec2 right = Vec2(b.y() - a.y(), a.x() - b.x()) / length;
    double nearest = std::numeric_limits<double>::infinity();
    for (const Edge& e : edges) {
      if (e.from == longest->from && e.to == longest->to) continue;
      const Vec2 p = mesh.point(e.from), along = mesh.point(e.to) - p;
      const double denominator = crossZ(right, along);
      if (denominator == 0) continue;
      const double s = crossZ(p - mid, along) / denominator;
      const double u = crossZ(p - mid, right) / denominator;
      if (s > 0 && u >= 0 && u <= 1) nearest = std::min(nearest, s);
    }
    if (!std::isfinite(nearest)) nearest = length;
    domain.holes.push_back(mid + 0.5 * nearest * right);
  }
  return domain;
}

}  // namespace fm
