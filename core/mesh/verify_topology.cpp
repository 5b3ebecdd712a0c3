#include "core/mesh/verify_topology.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>

#include "core/domain/domain_issue.h"
#include "core/domain/domain_topology.h"
#include "core/geometry/predicates.h"
#include "core/mesh/huge_pages.h"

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

// The passes over every triangle, vertex or corner run in chunks of this many on the run's
// threads; each writes only its own slots, and what they find is reported afterwards in index
// order, so the report is the same for any number of threads.
constexpr int kChunk = 1 << 13;

template <class F>
void forEachChunk(int n, F&& f) {
  tbb::parallel_for(tbb::blocked_range<int>(0, n, kChunk),
                    [&](const tbb::blocked_range<int>& r) { f(r.begin(), r.end()); });
}

class Verifier {
 public:
  Verifier(const TriMesh& mesh, const Domain& domain) : mesh_(mesh), domain_(domain) {}

  TopologyReport run() {
    checkPoints();
    checkTriangles();
    buildCorners();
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
    assignWithHugePages(pointOk_, static_cast<size_t>(numPoints()), std::uint8_t{0});
    forEachChunk(numPoints(), [&](int begin, int end) {
      for (int v = begin; v < end; ++v) pointOk_[static_cast<size_t>(v)] = finite(point(v));
    });
    for (int v = 0; v < numPoints(); ++v) {
      if (pointOk_[static_cast<size_t>(v)]) continue;
      add(Kind::InvalidPoint,
          "mesh vertex " + std::to_string(v) + " is not finite " + formatPoint(point(v)), point(v),
          {}, {v});
    }
  }

  void checkTriangles() {
    assignWithHugePages(valid_, static_cast<size_t>(numTriangles()), std::uint8_t{0});
    assignWithHugePages(ccw_, static_cast<size_t>(numTriangles()), std::uint8_t{0});
    forEachChunk(numTriangles(), [&](int begin, int end) {
      for (int t = begin; t < end; ++t) {
        const Triangle& tri = triangle(t);
        bool ok = tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2];
        for (int v : tri) ok = ok && v >= 0 && v < numPoints() && pointOk_[static_cast<size_t>(v)];
        valid_[static_cast<size_t>(t)] = ok;
        ccw_[static_cast<size_t>(t)] =
            ok && orient2d(point(tri[0]), point(tri[1]), point(tri[2])) > 0;
      }
    });
    for (int t = 0; t < numTriangles(); ++t) {
      if (ccw_[static_cast<size_t>(t)]) continue;
      const Triangle& tri = triangle(t);
      if (!valid_[static_cast<size_t>(t)]) {
        allValid_ = false;
        add(Kind::InvalidTriangle,
            triangleName(t, tri) + " names a missing, non-finite or repeated vertex", {0, 0}, {t});
        continue;
      }
      const Vec2 &a = point(tri[0]), &b = point(tri[1]), &c = point(tri[2]);
      const bool flat = orient2d(a, b, c) == 0;
      add(Kind::NotCounterClockwise,
          triangleName(t, tri) + (flat ? " is degenerate" : " is clockwise") + " at " +
              formatPoint((a + b + c) / 3),
          (a + b + c) / 3, {t}, {tri[0], tri[1], tri[2]});
    }
  }

  // The corners of the valid triangles, by vertex: corner k = 3t + c of vertex v is in
  // corners_[cornerStart_[v], cornerStart_[v + 1]), in increasing k.
  void buildCorners() {
    assignWithHugePages(cornerStart_, static_cast<size_t>(numPoints()) + 1, 0);
    for (int t = 0; t < numTriangles(); ++t)
      if (valid_[static_cast<size_t>(t)])
        for (int v : triangle(t)) ++cornerStart_[static_cast<size_t>(v) + 1];
    std::partial_sum(cornerStart_.begin(), cornerStart_.end(), cornerStart_.begin());
    assignWithHugePages(corners_, static_cast<size_t>(cornerStart_.back()), 0);
    std::vector<int> fill(cornerStart_.begin(), cornerStart_.end() - 1);
    for (int t = 0; t < numTriangles(); ++t)
      if (valid_[static_cast<size_t>(t)])
        for (int c = 0; c < 3; ++c)
          corners_[static_cast<size_t>(
              fill[static_cast<size_t>(triangle(t)[static_cast<size_t>(c)])]++)] = 3 * t + c;
  }
  bool used(int v) const {
    return cornerStart_[static_cast<size_t>(v)] < cornerStart_[static_cast<size_t>(v) + 1];
  }
  std::span<const int> cornersOf(int v) const {
    const size_t begin = static_cast<size_t>(cornerStart_[static_cast<size_t>(v)]);
    const size_t end = static_cast<size_t>(cornerStart_[static_cast<size_t>(v) + 1]);
    return {corners_.data() + begin, end - begin};
  }

  // The used vertices are bucketed by a grid over their bounding box, about two to a cell, in
  // linear time; points at the same coordinates fall in the same cell. Each cell is compared
  // within itself, and the groups are reported in the lexicographic order of their position.
  void findDuplicatePoints() {
    BBox box;
    int usedCount = 0;
    for (int v = 0; v < numPoints(); ++v)
      if (used(v)) box.extend(point(v)), ++usedCount;
    if (usedCount == 0) return;
    gridMin_ = box.min;
    const Vec2 extent = box.max - box.min;
    const double cells = std::max(1.0, 0.5 * usedCount);
    // Cells about square: nx / ny follows the box's aspect, each at least 1.
    const double aspect = extent.y() > 0 && extent.x() > 0 ? extent.x() / extent.y() : 1.0;
    auto count = [](double c) {
      return static_cast<int>(std::clamp(std::ceil(c), 1.0, double{1 << 20}));
    };
    gridX_ = extent.x() > 0 ? count(extent.y() > 0 ? std::sqrt(cells * aspect) : cells) : 1;
    gridY_ = extent.y() > 0 ? count(cells / gridX_) : 1;
    gridScale_ = Vec2(extent.x() > 0 ? gridX_ / extent.x() : 0.0,
                      extent.y() > 0 ? gridY_ / extent.y() : 0.0);
    if (!std::isfinite(gridScale_.x())) gridScale_.x() = 0;
    if (!std::isfinite(gridScale_.y())) gridScale_.y() = 0;

    const size_t numCells = static_cast<size_t>(gridX_) * static_cast<size_t>(gridY_);
    std::vector<int> cellOfVertex;
    assignWithHugePages(cellOfVertex, static_cast<size_t>(numPoints()), -1);
    forEachChunk(numPoints(), [&](int begin, int end) {
      for (int v = begin; v < end; ++v)
        if (used(v)) cellOfVertex[static_cast<size_t>(v)] = cellOf(point(v));
    });
    cellStart_.assign(numCells + 1, 0);
    for (int c : cellOfVertex)
      if (c >= 0) ++cellStart_[static_cast<size_t>(c) + 1];
    std::partial_sum(cellStart_.begin(), cellStart_.end(), cellStart_.begin());
    cellVertices_.resize(static_cast<size_t>(usedCount));
    {
      std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
      for (int v = 0; v < numPoints(); ++v)
        if (const int c = cellOfVertex[static_cast<size_t>(v)]; c >= 0)
          cellVertices_[static_cast<size_t>(fill[static_cast<size_t>(c)]++)] = v;
    }

    // The fill leaves each cell's vertices in increasing id; a group lists its vertices so.
    std::vector<std::vector<int>> groups;
    std::vector<int> cell;
    // Each cell ends sorted by (position, id), which vertexAt searches: a graded mesh may crowd
    // many vertices into one cell.
    for (size_t c = 0; c < numCells; ++c) {
      const int begin = cellStart_[c], end = cellStart_[c + 1];
      if (end - begin < 2) continue;
      std::stable_sort(cellVertices_.begin() + begin, cellVertices_.begin() + end,
                       [&](int p, int q) { return lexLess(point(p), point(q)); });
      cell.assign(cellVertices_.begin() + begin, cellVertices_.begin() + end);
      for (size_t i = 0; i < cell.size();) {
        size_t j = i + 1;
        while (j < cell.size() && point(cell[j]) == point(cell[i])) ++j;
        if (j - i > 1)
          groups.emplace_back(cell.begin() + static_cast<long>(i),
                              cell.begin() + static_cast<long>(j));
        i = j;
      }
    }
    std::sort(groups.begin(), groups.end(),
              [&](const auto& g, const auto& h) { return lexLess(point(g[0]), point(h[0])); });
    for (const std::vector<int>& group : groups)
      add(Kind::DuplicatePoint,
          "mesh vertices " + std::to_string(group[0]) + " and " + std::to_string(group[1]) +
              (group.size() > 2 ? " (and " + std::to_string(group.size() - 2) + " more)" : "") +
              " coincide at " + formatPoint(point(group[0])),
          point(group[0]), {}, group);
  }

  // The grid cell of a point inside the used vertices' box (clamped: rounding at the far edge).
  int cellOf(const Vec2& p) const {
    auto index = [](double f, int n) {
      return f >= 0 ? (f < n ? static_cast<int>(f) : n - 1) : 0;  // NaN: 0
    };
    const int cx = index((p.x() - gridMin_.x()) * gridScale_.x(), gridX_);
    const int cy = index((p.y() - gridMin_.y()) * gridScale_.y(), gridY_);
    return cy * gridX_ + cx;
  }

  // The used mesh vertex at exactly p (the lowest id, if several), or -1.
  int vertexAt(const Vec2& p) const {
    if (cellVertices_.empty() || !finite(p)) return -1;
    if (p.x() < gridMin_.x() || p.y() < gridMin_.y()) return -1;
    const size_t c = static_cast<size_t>(cellOf(p));
    const auto first = cellVertices_.begin() + cellStart_[c];
    const auto last = cellVertices_.begin() + cellStart_[c + 1];
    const auto it = std::lower_bound(first, last, p,
                                     [&](int v, const Vec2& q) { return lexLess(point(v), q); });
    return it != last && point(*it) == p ? *it : -1;
  }

  // Half-edge h = 3t + i runs along edge i of triangle t, from corner i + 1 to corner i + 2.
  // The half-edges of the edge from v to a larger w, in increasing h, from v's corners: corner
  // 3t + c starts half-edge 3t + (c + 2) % 3 (to apexNext) and ends 3t + (c + 1) % 3 (from
  // apexPrev).
  struct Incident {
    int other, halfEdge;
    bool operator<(const Incident& o) const {
      return other < o.other || (other == o.other && halfEdge < o.halfEdge);
    }
  };
  void incidentEdges(int v, bool larger, std::vector<Incident>& out) const {
    out.clear();
    for (int k : cornersOf(v)) {
      const int t = k / 3, c = k % 3;
      if (const int w = apexNext(k); !larger || w > v) out.push_back({w, 3 * t + (c + 2) % 3});
      if (const int w = apexPrev(k); !larger || w > v) out.push_back({w, 3 * t + (c + 1) % 3});
    }
    std::sort(out.begin(), out.end());
  }
  // The half-edges of the edge u-v, by triangle; empty when u-v is no edge.
  std::vector<int> halfEdgesOf(int u, int v) const {
    std::vector<Incident> incident;
    incidentEdges(u, false, incident);
    std::vector<int> found;
    for (const Incident& i : incident)
      if (i.other == v) found.push_back(i.halfEdge);
    return found;
  }

  // Every edge of the valid triangles, in the order of (smaller vertex, larger vertex), each
  // read from its smaller vertex's corners: in linear time, in parallel by vertex.
  void buildEdges() {
    const size_t numHalfEdges = 3 * static_cast<size_t>(numTriangles());
    assignWithHugePages(twin_, numHalfEdges, -1);
    assignWithHugePages(nonManifold_, numHalfEdges, std::uint8_t{0});
    struct Found {
      std::vector<int> boundary;
      std::vector<std::vector<int>> nonManifold;  // the half-edges of each such edge
    };
    const int numChunks = (numPoints() + kChunk - 1) / kChunk;
    std::vector<Found> found(static_cast<size_t>(numChunks));
    tbb::parallel_for(0, numChunks, [&](int chunk) {
      Found& out = found[static_cast<size_t>(chunk)];
      std::vector<Incident> incident;
      const int end = std::min(numPoints(), (chunk + 1) * kChunk);
      for (int v = chunk * kChunk; v < end; ++v) {
        incidentEdges(v, true, incident);
        for (size_t i = 0; i < incident.size();) {
          size_t j = i + 1;
          while (j < incident.size() && incident[j].other == incident[i].other) ++j;
          const int h0 = incident[i].halfEdge;
          if (j - i == 1) {
            out.boundary.push_back(h0);
          } else if (const int h1 = incident[i + 1].halfEdge; j - i == 2 && from(h0) == to(h1)) {
            twin_[static_cast<size_t>(h0)] = h1;
            twin_[static_cast<size_t>(h1)] = h0;
          } else {
            std::vector<int> edge;
            for (size_t k = i; k < j; ++k) {
              nonManifold_[static_cast<size_t>(incident[k].halfEdge)] = 1;
              edge.push_back(incident[k].halfEdge);
            }
            out.nonManifold.push_back(std::move(edge));
          }
          i = j;
        }
      }
    });
    // Reported in the edges' order; within a chunk the boundary edges and the non-manifold ones
    // are two lists, each in that order, and only the latter are issues.
    for (Found& f : found) {
      boundary_.insert(boundary_.end(), f.boundary.begin(), f.boundary.end());
      for (const std::vector<int>& edge : f.nonManifold) {
        const size_t count = edge.size();
        std::vector<int> triangles;
        for (int h : edge) triangles.push_back(h / 3);
        const int a = std::min(from(edge[0]), to(edge[0])),
                  b = std::max(from(edge[0]), to(edge[0]));
        add(Kind::NonManifoldEdge,
            "edge " + std::to_string(a) + "-" + std::to_string(b) + " has " +
                std::to_string(count) + " triangles" + (count == 2 ? " running the same way" : "") +
                " at " + formatPoint(0.5 * (point(a) + point(b))),
            0.5 * (point(a) + point(b)), triangles, {a, b});
      }
    }
  }

  // Around each vertex, the triangles linked through shared edges form fans. A closed fan must
  // wind exactly once; open fans must each turn less than a full circle and not overlap one
  // another. Windings are counted exactly: a counter-clockwise step of less than 180 degrees
  // crosses the +x axis exactly when it goes from the lower half-plane to the upper one.
  void checkFans() {
    // A vertex's walks visit its own corners only, so the vertices are checked in parallel.
    std::vector<std::uint8_t> visited;
    assignWithHugePages(visited, 3 * static_cast<size_t>(numTriangles()), std::uint8_t{0});
    const int numChunks = (numPoints() + kChunk - 1) / kChunk;
    std::vector<std::vector<std::pair<int, std::string>>> found(static_cast<size_t>(numChunks));
    tbb::parallel_for(0, numChunks, [&](int chunk) {
      std::vector<Fan> fans;
      const int end = std::min(numPoints(), (chunk + 1) * kChunk);
      for (int v = chunk * kChunk; v < end; ++v)
        if (std::string problem = fanProblem(v, visited, fans); !problem.empty())
          found[static_cast<size_t>(chunk)].emplace_back(v, std::move(problem));
    });
    for (const auto& chunk : found)
      for (const auto& [v, problem] : chunk) {
        std::vector<int> triangles;
        for (int k : cornersOf(v)) triangles.push_back(k / 3);
        add(Kind::OverlappingFan,
            "the triangles around mesh vertex " + std::to_string(v) + " at " +
                formatPoint(point(v)) + " overlap: " + problem,
            point(v), triangles, {v});
      }
  }

  struct Fan {
    int first, last;  // the vertices the fan's first and last edges run to
    int wraps;
    bool closed;
  };

  // What is wrong with the fans around v, or nothing.
  std::string fanProblem(int v, std::vector<std::uint8_t>& visited, std::vector<Fan>& fans) const {
    const int begin = cornerStart_[static_cast<size_t>(v)];
    const int end = cornerStart_[static_cast<size_t>(v) + 1];
    bool checkable = begin < end;
    for (int i = begin; i < end && checkable; ++i) {
      const int k = corners_[static_cast<size_t>(i)], t = k / 3;
      checkable = ccw_[static_cast<size_t>(t)];
      for (int e = 0; e < 3; ++e)
        checkable = checkable && !nonManifold_[static_cast<size_t>(3 * t + e)];
    }
    if (!checkable) return {};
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
    return problem;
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
    // Summed by fixed chunks, in parallel, then the chunks in order: the same for any threads.
    const int numChunks = (numTriangles() + kChunk - 1) / kChunk;
    std::vector<Sum> parts(static_cast<size_t>(numChunks));
    tbb::parallel_for(0, numChunks, [&](int chunk) {
      const int end = std::min(numTriangles(), (chunk + 1) * kChunk);
      for (int t = chunk * kChunk; t < end; ++t) {
        const Triangle& tri = triangle(t);
        parts[static_cast<size_t>(chunk)].add(0.5 *
                                              cross(point(tri[0]), point(tri[1]), point(tri[2])));
      }
    });
    Sum area;
    for (const Sum& part : parts) area.add(part.value());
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
      for (int h : halfEdgesOf(at, best)) onSegment_.emplace_back(h, s);
      at = best;
    }
  }

  const TriMesh& mesh_;
  const Domain& domain_;
  TopologyReport report_;
  // Bytes, not std::vector<bool>: the parallel passes write neighbouring flags.
  std::vector<std::uint8_t> pointOk_, valid_, ccw_, nonManifold_;
  bool allValid_ = true;
  // The used mesh vertices by grid cell (findDuplicatePoints).
  Vec2 gridMin_{0, 0}, gridScale_{0, 0};
  int gridX_ = 1, gridY_ = 1;
  std::vector<int> cellStart_, cellVertices_;
  std::vector<int> twin_, boundary_;
  std::vector<std::pair<int, int>> onSegment_;  // (half-edge, domain segment it lies on)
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
