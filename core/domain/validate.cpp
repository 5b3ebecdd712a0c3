#include "core/domain/validate.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "core/domain/domain_topology.h"
#include "core/domain/input_warnings.h"
#include "core/domain/segment_quadtree.h"
#include "core/geometry/predicates.h"

namespace fm {

namespace {

using Kind = DomainIssue::Kind;
using Severity = DomainIssue::Severity;

DomainIssue makeIssue(Kind kind, Vec2 point, std::vector<int> segments = {},
                      std::vector<int> vertices = {}) {
  DomainIssue issue;
  issue.kind = kind;
  issue.point = point;
  issue.segments = std::move(segments);
  issue.vertices = std::move(vertices);
  return issue;
}

Vec2 crossingPoint(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double ca = cross(c, d, a), cb = cross(c, d, b);
  const double t = ca / (ca - cb);
  return a + t * (b - a);
}

class Validator {
 public:
  explicit Validator(const Domain& domain) : domain_(domain) {}

  std::vector<DomainIssue> run() {
    if (domain_.vertices.empty() || domain_.segments.empty()) {
      DomainIssue issue = makeIssue(Kind::EmptyDomain, {0, 0});
      issue.detail =
          domain_.vertices.empty() ? "the domain has no vertices" : "the domain has no segments";
      issues_.push_back(issue);
    }
    checkVertices();
    checkPoints(domain_.holes, true);
    std::vector<Vec2> regionPoints;
    for (const Region& r : domain_.regions) regionPoints.push_back(r.point);
    checkPoints(regionPoints, false);
    checkSegmentIndices();
    findDuplicateVertices();
    buildIndex();
    findCrossingsAndOverlaps();
    findVerticesOnSegments();
    findPointsOnSegments(domain_.holes, true);
    findPointsOnSegments(regionPoints, false);
    if (!domain_.segments.empty() && !graphBroken_) checkTopology();
    if (topology_ && !hasErrors(issues_))
      for (DomainIssue& issue : inputWarnings(domain_, *topology_))
        issues_.push_back(std::move(issue));
    return std::move(issues_);
  }

 private:
  const Vec2& point(int v) const { return domain_.point(v); }
  int numVertices() const { return static_cast<int>(domain_.vertices.size()); }

  void add(DomainIssue issue, bool breaksGraph = false) {
    graphBroken_ |= breaksGraph;
    issues_.push_back(std::move(issue));
  }

  void checkVertices() {
    for (int v = 0; v < numVertices(); ++v) {
      const DomainVertex& vertex = domain_.vertices[static_cast<size_t>(v)];
      if (!finite(vertex.position))
        add(makeIssue(Kind::InvalidCoordinate, vertex.position, {}, {v}));
      if (!std::isfinite(vertex.targetSize) || vertex.targetSize < 0) {
        DomainIssue issue = makeIssue(Kind::InvalidTargetSize, vertex.position, {}, {v});
        issue.detail = "it is " + formatNumber(vertex.targetSize) +
                       "; a size must be a finite number, 0 for none";
        add(issue);
      }
    }
  }

  void checkPoints(const std::vector<Vec2>& points, bool holes) {
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
      if (finite(points[static_cast<size_t>(i)])) continue;
      DomainIssue issue = makeIssue(Kind::InvalidCoordinate, points[static_cast<size_t>(i)]);
      (holes ? issue.holes : issue.regions).push_back(i);
      add(issue);
    }
  }

  void checkSegmentIndices() {
    usable_.clear();
    for (int s = 0; s < static_cast<int>(domain_.segments.size()); ++s) {
      const Segment& seg = domain_.segments[static_cast<size_t>(s)];
      std::vector<int> missing;
      for (int v : {seg.a, seg.b})
        if (v < 0 || v >= numVertices()) missing.push_back(v);
      if (!missing.empty()) {
        DomainIssue issue = makeIssue(Kind::InvalidIndex, {0, 0}, {s}, missing);
        issue.detail = "the domain has " + std::to_string(numVertices()) + " vertices";
        add(issue);
        continue;
      }
      if (!finite(point(seg.a)) || !finite(point(seg.b))) continue;
      if (seg.a == seg.b || point(seg.a) == point(seg.b)) {
        DomainIssue issue = makeIssue(Kind::ZeroLengthSegment, point(seg.a), {s}, {seg.a, seg.b});
        if (seg.a == seg.b) {
          issue.vertices.pop_back();
          issue.detail = "both ends are vertex " + std::to_string(seg.a);
        }
        add(issue);
        continue;
      }
      usable_.push_back(s);
    }
    // Vertex -> usable segments, for the incidence questions below.
    incidentStart_.assign(static_cast<size_t>(numVertices()) + 1, 0);
    for (int s : usable_) {
      ++incidentStart_[static_cast<size_t>(domain_.segments[static_cast<size_t>(s)].a) + 1];
      ++incidentStart_[static_cast<size_t>(domain_.segments[static_cast<size_t>(s)].b) + 1];
    }
    std::partial_sum(incidentStart_.begin(), incidentStart_.end(), incidentStart_.begin());
    incident_.resize(2 * usable_.size());
    std::vector<int> fill(incidentStart_.begin(), incidentStart_.end() - 1);
    for (int s : usable_) {
      const Segment& seg = domain_.segments[static_cast<size_t>(s)];
      incident_[static_cast<size_t>(fill[static_cast<size_t>(seg.a)]++)] = s;
      incident_[static_cast<size_t>(fill[static_cast<size_t>(seg.b)]++)] = s;
    }
  }

  void findDuplicateVertices() {
    std::vector<int> order;
    for (int v = 0; v < numVertices(); ++v)
      if (finite(point(v))) order.push_back(v);
    std::sort(order.begin(), order.end(), [&](int u, int v) {
      return lexLess(point(u), point(v)) || (point(u) == point(v) && u < v);
    });
    for (size_t i = 0; i < order.size();) {
      size_t j = i + 1;
      while (j < order.size() && point(order[j]) == point(order[i])) ++j;
      if (j - i > 1) {
        std::vector<int> group(order.begin() + static_cast<long>(i),
                               order.begin() + static_cast<long>(j));
        add(makeIssue(Kind::DuplicateVertex, point(order[i]), {}, group), true);
      }
      i = j;
    }
  }

  void buildIndex() {
    std::vector<SegmentQuadtree::Ends> ends;
    ends.reserve(usable_.size());
    for (int s : usable_) {
      const Segment& seg = domain_.segments[static_cast<size_t>(s)];
      ends.emplace_back(point(seg.a), point(seg.b));
    }
    tree_ = SegmentQuadtree(std::move(ends));
  }

  void findCrossingsAndOverlaps() {
    for (const auto& [i, j] : tree_.candidatePairs()) {
      const int s = usable_[static_cast<size_t>(i)], t = usable_[static_cast<size_t>(j)];
      const Segment &p = domain_.segments[static_cast<size_t>(s)],
                    &q = domain_.segments[static_cast<size_t>(t)];
      const Vec2 &a = point(p.a), &b = point(p.b), &c = point(q.a), &d = point(q.b);
      switch (classifySegments(a, b, c, d)) {
        case SegmentRelation::ProperCross:
          add(makeIssue(Kind::CrossingSegments, crossingPoint(a, b, c, d), {s, t}), true);
          break;
        case SegmentRelation::CollinearOverlap: {
          // The overlap runs between the two middle ends in the order along the line.
          std::array<Vec2, 4> ends = {a, b, c, d};
          std::sort(ends.begin(), ends.end(), lexLess);
          DomainIssue issue = makeIssue(Kind::OverlappingSegments, ends[1], {s, t});
          const bool sameVertices = (p.a == q.a && p.b == q.b) || (p.a == q.b && p.b == q.a);
          if (sameVertices)
            issue.detail = "both join vertices " + std::to_string(std::min(p.a, p.b)) + " and " +
                           std::to_string(std::max(p.a, p.b));
          else if (ends[1] != ends[2])
            issue.detail = "up to " + formatPoint(ends[2]);
          add(issue, true);
          overlaps_.emplace_back(std::min(s, t), std::max(s, t));
          break;
        }
        default:
          break;
      }
    }
    std::sort(overlaps_.begin(), overlaps_.end());
  }

  bool overlapping(int s, int t) const {
    return std::binary_search(overlaps_.begin(), overlaps_.end(),
                              std::pair<int, int>(std::min(s, t), std::max(s, t)));
  }

  // A vertex strictly inside a segment: a T-junction, or a stray vertex on the boundary. Not
  // repeated for the ends of segments already reported as overlapping that segment.
  void findVerticesOnSegments() {
    for (int v = 0; v < numVertices(); ++v) {
      const Vec2& p = point(v);
      if (!finite(p)) continue;
      for (int k : tree_.near(p)) {
        const int s = usable_[static_cast<size_t>(k)];
        const Segment& seg = domain_.segments[static_cast<size_t>(s)];
        if (seg.a == v || seg.b == v || p == point(seg.a) || p == point(seg.b)) continue;
        if (!pointOnSegment(point(seg.a), point(seg.b), p)) continue;
        bool explained = false;
        for (int i = incidentStart_[static_cast<size_t>(v)];
             i < incidentStart_[static_cast<size_t>(v) + 1]; ++i)
          explained |= overlapping(incident_[static_cast<size_t>(i)], s);
        if (!explained) add(makeIssue(Kind::VertexOnSegment, p, {s}, {v}), true);
      }
    }
  }

  void findPointsOnSegments(const std::vector<Vec2>& points, bool holes) {
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
      const Vec2& p = points[static_cast<size_t>(i)];
      if (!finite(p)) continue;
      for (int k : tree_.near(p)) {
        const int s = usable_[static_cast<size_t>(k)];
        const Segment& seg = domain_.segments[static_cast<size_t>(s)];
        if (!pointOnSegment(point(seg.a), point(seg.b), p)) continue;
        DomainIssue issue = makeIssue(Kind::HoleOnSegment, p, {s});
        (holes ? issue.holes : issue.regions).push_back(i);
        issue.detail = "a point on a segment belongs to no face";
        add(issue);
        break;
      }
    }
  }

  void checkTopology() {
    topology_ = analyseTopology(domain_);
    const DomainTopology& topo = *topology_;
    bool anyMeshed = false;
    for (int f = 1; f < topo.numFaces(); ++f) anyMeshed |= topo.faceMeshed[static_cast<size_t>(f)];
    if (!anyMeshed) {
      DomainIssue issue = makeIssue(Kind::EmptyDomain, domain_.bounds().center());
      issue.detail = topo.numFaces() == 1 ? "the segments enclose no area"
                                          : "every enclosed face holds a hole point";
      add(issue);
    }
    findOpenChains(topo);
    for (int i = 0; i < static_cast<int>(domain_.holes.size()); ++i) {
      if (topo.holeFaces[static_cast<size_t>(i)] != 0) continue;
      DomainIssue issue = makeIssue(Kind::HoleOutsideDomain, domain_.holes[static_cast<size_t>(i)]);
      issue.holes = {i};
      issue.detail = "it is enclosed by no loop, so it removes nothing";
      add(issue);
    }
    for (int i = 0; i < static_cast<int>(domain_.regions.size()); ++i) {
      const int f = topo.regionFaces[static_cast<size_t>(i)];
      if (f < 0 || topo.faceMeshed[static_cast<size_t>(f)]) continue;
      DomainIssue issue =
          makeIssue(Kind::RegionOutsideDomain, domain_.regions[static_cast<size_t>(i)].point);
      issue.severity = Severity::Warning;
      issue.regions = {i};
      issue.detail = f == 0 ? "it is enclosed by no loop; its attribute is unused"
                            : "it is in a hole; its attribute is unused";
      add(issue);
    }
    for (int v = 0; v < numVertices(); ++v) {
      const bool onSegment =
          incidentStart_[static_cast<size_t>(v) + 1] > incidentStart_[static_cast<size_t>(v)];
      if (onSegment || !finite(point(v)) || referenced(v)) continue;
      DomainIssue issue = makeIssue(Kind::IsolatedVertex, point(v), {}, {v});
      issue.severity = Severity::Warning;
      issue.detail =
          std::binary_search(topo.isolatedVertices.begin(), topo.isolatedVertices.end(), v)
              ? "it is inside the meshed region and becomes a mesh vertex"
              : "it is outside the meshed region and is ignored";
      add(issue);
    }
  }

  // A vertex named only by unusable segments (zero length) is not isolated: that segment's issue
  // already covers it.
  bool referenced(int v) const {
    if (referencedByAny_.empty()) {
      referencedByAny_.assign(static_cast<size_t>(numVertices()), false);
      for (const Segment& s : domain_.segments)
        for (int u : {s.a, s.b})
          if (u >= 0 && u < numVertices()) referencedByAny_[static_cast<size_t>(u)] = true;
    }
    return referencedByAny_[static_cast<size_t>(v)];
  }

  // Segments with the same unmeshed face on both sides: loose chains that do not close around
  // anything, reported one connected chain at a time with its loose ends.
  void findOpenChains(const DomainTopology& topo) {
    std::vector<int> loose;
    for (int s : usable_) {
      const std::array<int, 2>& f = topo.segmentFaces[static_cast<size_t>(s)];
      if (f[0] >= 0 && f[0] == f[1] && !topo.faceMeshed[static_cast<size_t>(f[0])])
        loose.push_back(s);
    }
    if (loose.empty()) return;
    std::vector<int> parent(static_cast<size_t>(numVertices()));
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](int v) {
      while (parent[static_cast<size_t>(v)] != v)
        v = parent[static_cast<size_t>(v)] =
            parent[static_cast<size_t>(parent[static_cast<size_t>(v)])];
      return v;
    };
    for (int s : loose) {
      const Segment& seg = domain_.segments[static_cast<size_t>(s)];
      const int ra = root(seg.a), rb = root(seg.b);
      if (ra != rb) parent[static_cast<size_t>(std::max(ra, rb))] = std::min(ra, rb);
    }
    std::vector<std::pair<int, int>> byChain;  // (root, segment)
    for (int s : loose) byChain.emplace_back(root(domain_.segments[static_cast<size_t>(s)].a), s);
    std::sort(byChain.begin(), byChain.end());
    for (size_t i = 0; i < byChain.size();) {
      size_t j = i;
      std::vector<int> segments, ends;
      for (; j < byChain.size() && byChain[j].first == byChain[i].first; ++j) {
        const int s = byChain[j].second;
        segments.push_back(s);
        const Segment& seg = domain_.segments[static_cast<size_t>(s)];
        for (int v : {seg.a, seg.b})
          if (incidentStart_[static_cast<size_t>(v) + 1] - incidentStart_[static_cast<size_t>(v)] ==
              1)
            ends.push_back(v);
      }
      std::sort(ends.begin(), ends.end());
      const Segment& firstSegment = domain_.segments[static_cast<size_t>(segments.front())];
      const Vec2 where = ends.empty() ? point(firstSegment.a) : point(ends.front());
      DomainIssue issue = makeIssue(Kind::OpenLoop, where, segments, ends);
      issue.detail = ends.empty() ? "it joins parts of the boundary but bounds no face"
                                  : "a boundary must close";
      add(issue);
      i = j;
    }
  }

  const Domain& domain_;
  std::vector<DomainIssue> issues_;
  bool graphBroken_ = false;
  std::vector<int> usable_;  // segments with valid, finite, distinct ends
  std::vector<int> incidentStart_, incident_;
  std::vector<std::pair<int, int>> overlaps_;
  SegmentQuadtree tree_;
  std::optional<DomainTopology> topology_;
  mutable std::vector<bool> referencedByAny_;
};

}  // namespace

std::vector<DomainIssue> validate(const Domain& domain) {
  return Validator(domain).run();
}

bool hasErrors(const std::vector<DomainIssue>& issues) {
  return std::any_of(issues.begin(), issues.end(),
                     [](const DomainIssue& i) { return i.isError(); });
}

}  // namespace fm
