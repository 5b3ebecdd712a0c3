#include "core/mesh/verify_topology.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "core/domain/domain_issue.h"
#include "core/domain/domain_topology.h"
#include "core/geometry/predicates.h"
#include "core/mesh/half_edge_buckets.h"

namespace fm {

namespace {

using Kind = TopologyIssue::Kind;

// Exact: does direction o -> p come strictly before o -> q counter-clockwise from +x?
bool directionBefore(const Vec2& o, const Vec2& p, const Vec2& q) {
  const bool pu = upperHalf(o, p), qu = upperHalf(o, q);
  if (pu != qu) return pu;
  return orient2d(o, p, q) > 0;
}

std::string triangleName(int t, const Triangle& tri) {
  return "triangle " + std::to_string(t) + " (" + std::to_string(tri[0]) + ", " +
         std::to_string(tri[1]) + ", " + std::to_string(tri[2]) + ")";
}

// Compensated (Neumaier) sum: a 4M-triangle area stays accurate well below the 1e-9 tolerance.
class Sum {
 public:
  void add(double x) {
    const double t = sum_ + x;
    compensation_ += std::abs(sum_) >= std::abs(x) ? (sum_ - t) + x : (x - t) + sum_;
    sum_ = t;
  }
  double value() const { return sum_ + compensation_; }

 private:
  double sum_ = 0, compensation_ = 0;
};

class Verifier {
 public:
  Verifier(const TriMesh& mesh, const Domain& domain) : mesh_(mesh), domain_(domain) {}

  TopologyReport run() {
    checkPoints();
    checkTriangles();
    findDuplicatePoints();
    buildEdges();
    checkFans();
    checkAgainstDomain();
    return std::move(report_);
  }

 private:
  int numPoints() const { return mesh_.numPoints(); }
  int numTriangles() const { return mesh_.numTriangles(); }
  const Vec2& point(int v) const { return mesh_.point(v); }
  const Triangle& triangle(int t) const { return mesh_.triangle(t); }
  int from(int h) const { return triangle(h / 3)[static_cast<size_t>((h % 3 + 1) % 3)]; }
  int to(int h) const { return triangle(h / 3)[static_cast<size_t>((h % 3 + 2) % 3)]; }

  void add(Kind kind, std::string message, Vec2 where, std::vector<int> triangles = {},
           std::vector<int> vertices = {}, int segment = -1) {
    ++report_.totalIssues;
    if (report_.issues.size() >= TopologyReport::kMaxKept) return;
    TopologyIssue issue;
    issue.kind = kind;
    issue.message = std::move(message);
    issue.point = where;
    issue.triangles = std::move(triangles);
    issue.vertices = std::move(vertices);
    issue.segment = segment;
    report_.issues.push_back(std::move(issue));
  }

  void checkPoints() {
    pointOk_.assign(static_cast<size_t>(numPoints()), true);
    for (int v = 0; v < numPoints(); ++v) {
      if (finite(point(v))) continue;
      pointOk_[static_cast<size_t>(v)] = false;
      add(Kind::InvalidPoint,
          "mesh vertex " + std::to_string(v) + " is not finite " + formatPoint(point(v)), point(v),
          {}, {v});
    }
  }

  void checkTriangles() {
    valid_.assign(static_cast<size_t>(numTriangles()), false);
    ccw_.assign(static_cast<size_t>(numTriangles()), false);
    for (int t = 0; t < numTriangles(); ++t) {
      const Triangle& tri = triangle(t);
      bool ok = tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2];
      for (int v : tri) ok = ok && v >= 0 && v < numPoints() && pointOk_[static_cast<size_t>(v)];
      if (!ok) {
        add(Kind::InvalidTriangle,
            triangleName(t, tri) + " names a missing, non-finite or repeated vertex", {0, 0}, {t});
        continue;
      }
      valid_[static_cast<size_t>(t)] = true;
      const Vec2 &a = point(tri[0]), &b = point(tri[1]), &c = point(tri[2]);
      if (orient2d(a, b, c) > 0) {
        ccw_[static_cast<size_t>(t)] = true;
        continue;
      }
      const bool flat = orient2d(a, b, c) == 0;
      add(Kind::NotCounterClockwise,
          triangleName(t, tri) + (flat ? " is degenerate" : " is clockwise") + " at " +
              formatPoint((a + b + c) / 3),
          (a + b + c) / 3, {t}, {tri[0], tri[1], tri[2]});
    }
    allValid_ = std::all_of(valid_.begin(), valid_.end(), [](bool v) { return v; });
  }

  void findDuplicatePoints() {
    std::vector<bool> used(static_cast<size_t>(numPoints()), false);
    for (int t = 0; t < numTriangles(); ++t)
      if (valid_[static_cast<size_t>(t)])
        for (int v : triangle(t)) used[static_cast<size_t>(v)] = true;
    for (int v = 0; v < numPoints(); ++v)
      if (used[static_cast<size_t>(v)]) byPosition_.push_back({point(v), v});
    // Sorting copies of the coordinates, not ids, keeps the sort cache-friendly on big meshes.
    std::sort(byPosition_.begin(), byPosition_.end(), [](const Placed& p, const Placed& q) {
      return lexLess(p.position, q.position) || (p.position == q.position && p.vertex < q.vertex);
    });
    for (size_t i = 0; i < byPosition_.size();) {
      size_t j = i + 1;
      while (j < byPosition_.size() && byPosition_[j].position == byPosition_[i].position) ++j;
      if (j - i > 1) {
        std::vector<int> group;
        for (size_t k = i; k < j; ++k) group.push_back(byPosition_[k].vertex);
        add(Kind::DuplicatePoint,
            "mesh vertices " + std::to_string(group[0]) + " and " + std::to_string(group[1]) +
                (group.size() > 2 ? " (and " + std::to_string(group.size() - 2) + " more)" : "") +
                " coincide at " + formatPoint(point(group[0])),
            point(group[0]), {}, group);
      }
      i = j;
    }
  }

  // The used mesh vertex at exactly p, or -1.
  int vertexAt(const Vec2& p) const {
    auto it =
        std::lower_bound(byPosition_.begin(), byPosition_.end(), p,
                         [](const Placed& v, const Vec2& q) { return lexLess(v.position, q); });
    return it != byPosition_.end() && it->position == p ? it->vertex : -1;
  }

  // Half-edge h = 3t + i runs along edge i of triangle t (HalfEdgeBuckets).
  void buildEdges() {
    const size_t numHalfEdges = 3 * static_cast<size_t>(numTriangles());
    twin_.assign(numHalfEdges, -1);
    nonManifold_.assign(numHalfEdges, false);
    edges_.emplace(mesh_.triangles, numPoints(), &valid_);
    edges_->forEachEdge([&](std::span<const int> edge) {
      const size_t count = edge.size();
      if (count == 1) {
        boundary_.push_back(edge[0]);
      } else if (count == 2 && from(edge[0]) == to(edge[1])) {
        twin_[static_cast<size_t>(edge[0])] = edge[1];
        twin_[static_cast<size_t>(edge[1])] = edge[0];
      } else {
        std::vector<int> triangles;
        for (int h : edge) {
          nonManifold_[static_cast<size_t>(h)] = true;
          triangles.push_back(h / 3);
        }
        const int a = edges_->lower(edge[0]), b = edges_->upper(edge[0]);
        add(Kind::NonManifoldEdge,
            "edge " + std::to_string(a) + "-" + std::to_string(b) + " has " +
                std::to_string(count) + " triangles" + (count == 2 ? " running the same way" : "") +
                " at " + formatPoint(0.5 * (point(a) + point(b))),
            0.5 * (point(a) + point(b)), triangles, {a, b});
      }
    });
  }

  // Around each vertex, the triangles linked through shared edges form fans. A closed fan must
  // wind exactly once; open fans must each turn less than a full circle and not overlap one
  // another. Windings are counted exactly: a counter-clockwise step of less than 180 degrees
  // crosses the +x axis exactly when it goes from the lower half-plane to the upper one.
  void checkFans() {
    cornerStart_.assign(static_cast<size_t>(numPoints()) + 1, 0);
    for (int t = 0; t < numTriangles(); ++t)
      if (valid_[static_cast<size_t>(t)])
        for (int v : triangle(t)) ++cornerStart_[static_cast<size_t>(v) + 1];
    std::partial_sum(cornerStart_.begin(), cornerStart_.end(), cornerStart_.begin());
    corners_.resize(static_cast<size_t>(cornerStart_.back()));
    std::vector<int> fill(cornerStart_.begin(), cornerStart_.end() - 1);
    for (int t = 0; t < numTriangles(); ++t)
      if (valid_[static_cast<size_t>(t)])
        for (int c = 0; c < 3; ++c)
          corners_[static_cast<size_t>(
              fill[static_cast<size_t>(triangle(t)[static_cast<size_t>(c)])]++)] = 3 * t + c;

    std::vector<std::uint8_t> visited(3 * static_cast<size_t>(numTriangles()), 0);
    struct Fan {
      int first, last;  // the vertices the fan's first and last edges run to
      int wraps;
      bool closed;
    };
    std::vector<Fan> fans;
    for (int v = 0; v < numPoints(); ++v) {
      const int begin = cornerStart_[static_cast<size_t>(v)];
      const int end = cornerStart_[static_cast<size_t>(v) + 1];
      bool checkable = begin < end;
      for (int i = begin; i < end && checkable; ++i) {
        const int k = corners_[static_cast<size_t>(i)], t = k / 3;
        checkable = ccw_[static_cast<size_t>(t)];
        for (int e = 0; e < 3; ++e)
          checkable = checkable && !nonManifold_[static_cast<size_t>(3 * t + e)];
      }
      if (!checkable) continue;
      const Vec2& o = point(v);
      fans.clear();
      auto walk = [&](int startCorner) {
        Fan fan{apexNext(startCorner), -1, 0, false};
        int k = startCorner;
        while (true) {
          visited[static_cast<size_t>(k)] = 1;
          const int a = apexNext(k), b = apexPrev(k);
          if (!upperHalf(o, point(a)) && upperHalf(o, point(b))) ++fan.wraps;
          fan.last = b;
          const int next = nextAround(k);
          if (next < 0) break;
          if (next == startCorner) {
            fan.closed = true;
            break;
          }
          if (visited[static_cast<size_t>(next)]) break;
          k = next;
        }
        fans.push_back(fan);
      };
      for (int i = begin; i < end; ++i) {
        const int k = corners_[static_cast<size_t>(i)];
        if (!visited[static_cast<size_t>(k)] && previousAround(k) < 0) walk(k);
      }
      for (int i = begin; i < end; ++i) {
        const int k = corners_[static_cast<size_t>(i)];
        if (!visited[static_cast<size_t>(k)]) walk(k);
      }
      std::string problem;
      if (fans.size() > 1) {
        for (const Fan& f : fans)
          if (f.closed) problem = "a closed fan shares the vertex with others";
      }
      for (const Fan& f : fans) {
        if (!problem.empty()) break;
        if (f.closed && f.wraps != 1)
          problem = "they wind " + std::to_string(f.wraps) + " times around it";
        if (!f.closed &&
            !(f.wraps == 0 || (f.wraps == 1 && directionBefore(o, point(f.last), point(f.first)))))
          problem = "they turn a full circle or more around it";
      }
      if (problem.empty() && fans.size() > 1) {
        std::sort(fans.begin(), fans.end(), [&](const Fan& x, const Fan& y) {
          return directionBefore(o, point(x.first), point(y.first));
        });
        for (size_t i = 0; i < fans.size() && problem.empty(); ++i) {
          const Fan& f = fans[i];
          const bool wraps = f.wraps == 1;
          if (i + 1 < fans.size()) {
            const Fan& g = fans[i + 1];
            // g must start strictly after f ends; a fan that passes +x covers every later start.
            if (wraps || !directionBefore(o, point(f.first), point(g.first)) ||
                !directionBefore(o, point(f.last), point(g.first)))
              problem = "fans of triangles overlap";
          } else if (wraps && !directionBefore(o, point(f.last), point(fans[0].first))) {
            problem = "fans of triangles overlap";
          }
        }
      }
      if (problem.empty()) continue;
      std::vector<int> triangles;
      for (int i = begin; i < end; ++i) triangles.push_back(corners_[static_cast<size_t>(i)] / 3);
      add(Kind::OverlappingFan,
          "the triangles around mesh vertex " + std::to_string(v) + " at " + formatPoint(o) +
              " overlap: " + problem,
          o, triangles, {v});
    }
  }

  // Corner k = 3t + c is vertex v at corner c of t; t turns from apexNext(k) to apexPrev(k).
  int apexNext(int k) const { return triangle(k / 3)[static_cast<size_t>((k % 3 + 1) % 3)]; }
  int apexPrev(int k) const { return triangle(k / 3)[static_cast<size_t>((k % 3 + 2) % 3)]; }
  // The corner at the same vertex in the triangle counter-clockwise after k's (across the edge
  // from apexPrev to the vertex), or -1.
  int nextAround(int k) const {
    const int t = k / 3, c = k % 3;
    const int twin = twin_[static_cast<size_t>(3 * t + (c + 1) % 3)];
    if (twin < 0) return -1;
    return 3 * (twin / 3) + (twin % 3 + 1) % 3;
  }
  int previousAround(int k) const {
    const int t = k / 3, c = k % 3;
    const int twin = twin_[static_cast<size_t>(3 * t + (c + 2) % 3)];
    if (twin < 0) return -1;
    return 3 * (twin / 3) + (twin % 3 + 2) % 3;
  }

  // Position along a segment: the coordinate that changes most along it, signed so it grows from
  // a to b. Exact.
  struct Axis {
    bool useX;
    double sign;
    double along(const Vec2& p) const { return sign * (useX ? p.x() : p.y()); }
  };
  // A segment 1 ulp off vertical is ordered by y: its split points' x may round either way.
  static Axis axisOf(const Vec2& a, const Vec2& b) {
    const bool useX = std::abs(b.x() - a.x()) >= std::abs(b.y() - a.y());
    const double s = useX ? (b.x() > a.x() ? 1.0 : -1.0) : (b.y() > a.y() ? 1.0 : -1.0);
    return {useX, s};
  }

  void checkAgainstDomain() {
    const DomainTopology topo = analyseTopology(domain_);
    const size_t numSegments = domain_.segments.size();
    std::vector<std::uint8_t> sides(numSegments, 0);  // 1: meshed left of a -> b, 2: right
    for (const auto& e : topo.boundaryEdges) {
      const Segment& s = domain_.segments[static_cast<size_t>(e.segment)];
      sides[static_cast<size_t>(e.segment)] |= e.edge.first == s.a ? 1 : 2;
    }
    std::vector<int> meshVertex(domain_.vertices.size(), -2);  // -2: not looked up yet
    std::vector<bool> reportedMissing(domain_.vertices.size(), false);
    auto lookUp = [&](int d) {
      int& m = meshVertex[static_cast<size_t>(d)];
      if (m == -2) m = vertexAt(domain_.point(d));
      if (m < 0 && !reportedMissing[static_cast<size_t>(d)]) {
        reportedMissing[static_cast<size_t>(d)] = true;
        add(Kind::MissingDomainVertex,
            "domain vertex " + std::to_string(d) + " at " + formatPoint(domain_.point(d)) +
                " is no vertex of the mesh",
            domain_.point(d));
      }
      return m;
    };

    for (size_t s = 0; s < numSegments; ++s) {
      if (!sides[s]) continue;
      const Segment& seg = domain_.segments[s];
      const int start = lookUp(seg.a), goal = lookUp(seg.b);
      if (start < 0 || goal < 0) continue;
      walkSegment(static_cast<int>(s), start, goal);
    }
    for (int d : topo.isolatedVertices) lookUp(d);
    std::sort(onSegment_.begin(), onSegment_.end());
    auto segmentOf = [&](int h) {
      auto it = std::lower_bound(onSegment_.begin(), onSegment_.end(), std::pair<int, int>(h, -1));
      return it != onSegment_.end() && it->first == h ? it->second : -1;
    };

    for (int h : boundary_) {
      const int s = segmentOf(h);
      const int u = from(h), v = to(h);
      const Vec2 mid = 0.5 * (point(u) + point(v));
      const std::string name = "mesh boundary edge " + std::to_string(u) + "-" + std::to_string(v) +
                               " of triangle " + std::to_string(h / 3);
      if (s < 0) {
        add(Kind::BoundaryEdgeOffSegment,
            name + " lies on no domain segment at " + formatPoint(mid), mid, {h / 3}, {u, v});
        continue;
      }
      const Segment& seg = domain_.segments[static_cast<size_t>(s)];
      const Axis axis = axisOf(domain_.point(seg.a), domain_.point(seg.b));
      const std::uint8_t need = axis.along(point(v)) > axis.along(point(u)) ? 1 : 2;
      if (sides[static_cast<size_t>(s)] == 3)
        add(Kind::BoundaryEdgeOffSegment,
            name + " lies on interior segment " + std::to_string(s) +
                " but has a triangle on one side only, at " + formatPoint(mid),
            mid, {h / 3}, {u, v}, s);
      else if (!(sides[static_cast<size_t>(s)] & need))
        add(Kind::BoundaryEdgeOffSegment,
            name + " has its triangle outside the meshed region, beyond segment " +
                std::to_string(s) + ", at " + formatPoint(mid),
            mid, {h / 3}, {u, v}, s);
    }
    for (const auto& [h, s] : onSegment_) {
      const int t = twin_[static_cast<size_t>(h)];
      if (t < h || sides[static_cast<size_t>(s)] == 3) continue;
      const int u = from(h), v = to(h);
      const Vec2 mid = 0.5 * (point(u) + point(v));
      add(Kind::MeshAcrossBoundary,
          "triangles " + std::to_string(h / 3) + " and " + std::to_string(t / 3) +
              " lie on both sides of boundary segment " + std::to_string(s) + " at " +
              formatPoint(mid),
          mid, {h / 3, t / 3}, {u, v}, s);
    }

    if (!allValid_) return;  // the area of a mesh with broken triangles means nothing
    Sum area;
    for (const Triangle& tri : mesh_.triangles)
      area.add(0.5 * cross(point(tri[0]), point(tri[1]), point(tri[2])));
    const double expected = topo.meshedArea;
    if (std::abs(area.value() - expected) > 1e-9 * std::max(std::abs(expected), 1e-300))
      add(Kind::AreaMismatch,
          "the mesh's area " + formatNumber(area.value()) +
              " differs from the domain's meshed area " + formatNumber(expected),
          mesh_.bounds().center());
  }

  // Follows mesh edges from start to goal along domain segment s, marking them with s.
  void walkSegment(int s, int start, int goal) {
    const Segment& seg = domain_.segments[static_cast<size_t>(s)];
    const Vec2 &a = domain_.point(seg.a), &b = domain_.point(seg.b);
    const Axis axis = axisOf(a, b);
    const double length = (b - a).norm();
    const double magnitude =
        std::max({std::abs(a.x()), std::abs(a.y()), std::abs(b.x()), std::abs(b.y())});
    const double tolerance = 1e-12 * (magnitude + length);
    auto near = [&](const Vec2& p) { return std::abs(cross(a, b, p)) <= tolerance * length; };
    int at = start;
    while (at != goal) {
      // The nearest next vertex exactly on the segment; failing that, the nearest within rounding
      // of it (a split point computed in floating point). An interior point a refinement put
      // within rounding of the segment is not taken while an exact one continues it.
      int exact = -1, rounded = -1;
      for (int i = cornerStart_[static_cast<size_t>(at)];
           i < cornerStart_[static_cast<size_t>(at) + 1]; ++i) {
        const int k = corners_[static_cast<size_t>(i)];
        for (int w : {apexNext(k), apexPrev(k)}) {
          const double x = axis.along(point(w));
          if (x <= axis.along(point(at)) || x > axis.along(b)) continue;
          auto keepNearest = [&](int& best) {
            if (best < 0 || x < axis.along(point(best))) best = w;
          };
          if (orient2d(a, b, point(w)) == 0)
            keepNearest(exact);
          else if (near(point(w)))
            keepNearest(rounded);
        }
      }
      const int best = exact >= 0 ? exact : rounded;
      if (best < 0 || (axis.along(point(best)) == axis.along(b) && best != goal)) {
        add(Kind::SegmentNotRecovered,
            "domain segment " + std::to_string(s) + " from " + formatPoint(a) + " to " +
                formatPoint(b) +
                " is not a union of mesh edges: none continues it from mesh vertex " +
                std::to_string(at) + " at " + formatPoint(point(at)),
            point(at), {}, {at}, s);
        return;
      }
      for (int h : edges_->edge(at, best)) onSegment_.emplace_back(h, s);
      at = best;
    }
  }

  const TriMesh& mesh_;
  const Domain& domain_;
  TopologyReport report_;
  std::vector<bool> pointOk_, valid_, ccw_, nonManifold_;
  bool allValid_ = true;
  struct Placed {
    Vec2 position;
    int vertex;
  };
  std::vector<Placed> byPosition_;  // used mesh vertices sorted by position
  std::vector<int> twin_, boundary_;
  std::vector<std::pair<int, int>> onSegment_;  // (half-edge, domain segment it lies on)
  std::optional<HalfEdgeBuckets> edges_;        // of the valid triangles
  std::vector<int> cornerStart_, corners_;
};

}  // namespace

const char* topologyIssueKindName(TopologyIssue::Kind kind) {
  switch (kind) {
    case Kind::InvalidPoint:
      return "invalid_point";
    case Kind::InvalidTriangle:
      return "invalid_triangle";
    case Kind::NotCounterClockwise:
      return "not_counter_clockwise";
    case Kind::DuplicatePoint:
      return "duplicate_point";
    case Kind::NonManifoldEdge:
      return "non_manifold_edge";
    case Kind::OverlappingFan:
      return "overlapping_fan";
    case Kind::MissingDomainVertex:
      return "missing_domain_vertex";
    case Kind::SegmentNotRecovered:
      return "segment_not_recovered";
    case Kind::BoundaryEdgeOffSegment:
      return "boundary_edge_off_segment";
    case Kind::MeshAcrossBoundary:
      return "mesh_across_boundary";
    case Kind::AreaMismatch:
      return "area_mismatch";
  }
  return "unknown";
}

TopologyReport verifyTopology(const TriMesh& mesh, const Domain& domain) {
  return Verifier(mesh, domain).run();
}

bool TopologyReport::has(TopologyIssue::Kind kind) const {
  return std::any_of(issues.begin(), issues.end(),
                     [kind](const TopologyIssue& i) { return i.kind == kind; });
}

std::string TopologyReport::summary(size_t lines) const {
  if (ok()) return "ok";
  std::string text =
      std::to_string(totalIssues) + " topology issue" + (totalIssues == 1 ? "" : "s");
  for (size_t i = 0; i < issues.size() && i < lines; ++i) text += "\n  " + issues[i].message;
  if (static_cast<std::int64_t>(std::min(lines, issues.size())) < totalIssues) text += "\n  ...";
  return text;
}

}  // namespace fm
