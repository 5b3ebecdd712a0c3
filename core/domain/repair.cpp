#include "core/domain/repair.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "core/domain/validate.h"
#include "core/geometry/predicates.h"

namespace fm {

namespace {

using K = RepairChange::Kind;
using IssueKind = DomainIssue::Kind;

// A crossing point is rounded, so it may land on another vertex or segment: a few rounds settle
// that. Real outlines need two.
constexpr int kMaxRounds = 8;

struct WorkSegment {
  int a = -1, b = -1;
  int marker = 0;
  int origin = -1;  // the input segment it is (a piece of); -1 for one the repair added
  bool alive = true;
};

class Repairer {
 public:
  Repairer(const Domain& input, double tolerance)
      : input_(input),
        tolerance_(tolerance),
        snap_(1e-9 * std::max(input.bounds().size().x(), input.bounds().size().y())),
        numInput_(static_cast<int>(input.vertices.size())) {
    vertices_ = input.vertices;
    inputDegree_.assign(vertices_.size(), 0);
    for (int s = 0; s < static_cast<int>(input.segments.size()); ++s) {
      const Segment& seg = input.segments[static_cast<size_t>(s)];
      segments_.push_back({seg.a, seg.b, seg.marker, s, true});
      if (usable(segments_.back()))
        for (int v : {seg.a, seg.b}) ++inputDegree_[static_cast<size_t>(v)];
    }
    merged_.assign(vertices_.size(), false);
  }

  RepairResult run() {
    RepairResult result;
    for (int round = 0; round < kMaxRounds; ++round) {
      const std::vector<DomainIssue> issues = currentIssues();
      if (!hasErrors(issues)) break;
      const size_t before = changes_.size();
      mergeDuplicates(issues);
      removeZeroLength();
      splitAtIssues(issues);
      removeRepeats();
      removeSpikes();
      removeLobes();
      closeGaps();
      compactSegments();
      if (changes_.size() == before) break;
    }
    result.domain = compacted();
    result.changes = std::move(changes_);
    result.remaining = validate(result.domain);
    return result;
  }

 private:
  bool usable(const WorkSegment& s) const {
    const int n = static_cast<int>(vertices_.size());
    return s.alive && s.a >= 0 && s.b >= 0 && s.a < n && s.b < n;
  }
  const Vec2& point(int v) const { return vertices_[static_cast<size_t>(v)].position; }

  // The domain as it stands, without the vertices merged away, and its issues with their
  // vertex ids turned back into the repair's own (the segments are the same, in order).
  std::vector<DomainIssue> currentIssues() const {
    Domain d;
    std::vector<int> workId, currentId(vertices_.size(), -1);
    for (size_t v = 0; v < vertices_.size(); ++v) {
      if (merged_[v]) continue;
      currentId[v] = static_cast<int>(d.vertices.size());
      workId.push_back(static_cast<int>(v));
      d.vertices.push_back(vertices_[v]);
    }
    const int n = static_cast<int>(vertices_.size());
    auto toCurrent = [&](int v) { return v >= 0 && v < n ? currentId[static_cast<size_t>(v)] : v; };
    for (const WorkSegment& s : segments_)
      d.segments.push_back({toCurrent(s.a), toCurrent(s.b), s.marker});
    d.holes = input_.holes;
    d.regions = input_.regions;
    std::vector<DomainIssue> issues = validate(d);
    const int m = static_cast<int>(workId.size());
    for (DomainIssue& issue : issues)
      for (int& v : issue.vertices)
        if (v >= 0 && v < m) v = workId[static_cast<size_t>(v)];
    return issues;
  }

  // The input's vertex ids among ids, for a report.
  std::vector<int> inputVertices(std::vector<int> ids) const {
    ids.erase(
        std::remove_if(ids.begin(), ids.end(), [&](int v) { return v < 0 || v >= numInput_; }),
        ids.end());
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
  }
  std::vector<int> origins(std::initializer_list<int> segments) const {
    std::vector<int> ids;
    for (int s : segments)
      if (s >= 0 && segments_[static_cast<size_t>(s)].origin >= 0)
        ids.push_back(segments_[static_cast<size_t>(s)].origin);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
  }
  void report(K kind, const Vec2& where, std::vector<int> vertices, std::vector<int> segments,
              std::string detail = {}) {
    changes_.push_back(
        {kind, where, inputVertices(std::move(vertices)), std::move(segments), std::move(detail)});
  }

  // Coincident vertices become the lowest of their ids.
  void mergeDuplicates(const std::vector<DomainIssue>& issues) {
    std::vector<int> target(vertices_.size());
    std::iota(target.begin(), target.end(), 0);
    bool any = false;
    for (const DomainIssue& issue : issues) {
      if (issue.kind != IssueKind::DuplicateVertex || issue.vertices.size() < 2) continue;
      const int keep = *std::min_element(issue.vertices.begin(), issue.vertices.end());
      for (int v : issue.vertices) {
        if (v == keep) continue;
        target[static_cast<size_t>(v)] = keep;
        merged_[static_cast<size_t>(v)] = true;
        inputDegree_[static_cast<size_t>(keep)] += inputDegree_[static_cast<size_t>(v)];
      }
      report(K::MergedVertices, issue.point, issue.vertices, {});
      any = true;
    }
    if (!any) return;
    for (WorkSegment& s : segments_) {
      if (!usable(s)) continue;
      s.a = target[static_cast<size_t>(s.a)];
      s.b = target[static_cast<size_t>(s.b)];
    }
  }

  void removeZeroLength() {
    for (int i = 0; i < static_cast<int>(segments_.size()); ++i) {
      WorkSegment& s = segments_[static_cast<size_t>(i)];
      if (!usable(s) || (s.a != s.b && point(s.a) != point(s.b))) continue;
      report(K::RemovedSegment, point(s.a), {s.a, s.b}, origins({i}), "it had zero length");
      s.alive = false;
    }
  }

  int addVertex(const Vec2& p, int marker) {
    vertices_.push_back({p, 0.0, marker});
    inputDegree_.push_back(2);  // a point on the input's segments, never one of its loose ends
    merged_.push_back(false);
    return static_cast<int>(vertices_.size()) - 1;
  }

  // Crossings get a vertex each; segments are split at the crossings, at the vertices inside
  // them, and at the ends of the segments they overlap, so overlapping runs become repeated
  // pieces (removeRepeats keeps one).
  void splitAtIssues(const std::vector<DomainIssue>& issues) {
    std::vector<std::vector<int>> cuts(segments_.size());
    auto cutAt = [&](int s, int v) {
      const WorkSegment& seg = segments_[static_cast<size_t>(s)];
      if (!usable(seg) || v == seg.a || v == seg.b || point(v) == point(seg.a) ||
          point(v) == point(seg.b))
        return false;
      cuts[static_cast<size_t>(s)].push_back(v);
      return true;
    };
    for (const DomainIssue& issue : issues) {
      if (issue.segments.empty()) continue;
      const int s = issue.segments[0];
      if (s < 0 || s >= static_cast<int>(segments_.size()) ||
          !usable(segments_[static_cast<size_t>(s)]))
        continue;
      switch (issue.kind) {
        case IssueKind::CrossingSegments: {
          const int t = issue.segments[1];
          if (!usable(segments_[static_cast<size_t>(t)])) break;
          // A crossing a rounding error from an end of either segment is that end touching the
          // other segment: a new vertex there would sit 1e-13 from the end, which no mesher
          // that works in floating point can separate.
          int v = -1;
          double nearest = snap_;
          for (int end : {segments_[static_cast<size_t>(s)].a, segments_[static_cast<size_t>(s)].b,
                          segments_[static_cast<size_t>(t)].a, segments_[static_cast<size_t>(t)].b})
            if (const double d = (point(end) - issue.point).norm(); d <= nearest) {
              nearest = d;
              v = end;
            }
          if (v < 0) v = addVertex(issue.point, segments_[static_cast<size_t>(s)].marker);
          cutAt(s, v);
          cutAt(t, v);
          report(K::SplitCrossing, point(v),
                 v < numInput_ ? std::vector<int>{v} : std::vector<int>{}, origins({s, t}));
          break;
        }
        case IssueKind::VertexOnSegment: {
          const int v = issue.vertices[0];
          if (merged_[static_cast<size_t>(v)]) break;  // its twin is checked next round
          if (cutAt(s, v)) report(K::SplitAtVertex, issue.point, {v}, origins({s}));
          break;
        }
        case IssueKind::OverlappingSegments: {
          const int t = issue.segments[1];
          if (!usable(segments_[static_cast<size_t>(t)])) break;
          for (auto [into, from] : {std::pair{s, t}, std::pair{t, s}}) {
            const WorkSegment& host = segments_[static_cast<size_t>(into)];
            const WorkSegment& other = segments_[static_cast<size_t>(from)];
            for (int v : {other.a, other.b})
              if (pointOnSegment(point(host.a), point(host.b), point(v))) cutAt(into, v);
          }
          const std::vector<int> pair = origins({s, t});
          overlapReported_.insert(pair);
          report(K::MergedOverlap, issue.point, {}, pair, issue.detail);
          break;
        }
        default:
          break;
      }
    }
    for (size_t s = 0; s < cuts.size(); ++s) {
      if (cuts[s].empty()) continue;
      const WorkSegment seg = segments_[s];
      const Vec2 a = point(seg.a), direction = point(seg.b) - a;
      std::vector<int>& on = cuts[s];
      std::sort(on.begin(), on.end(), [&](int u, int v) {
        return (point(u) - a).dot(direction) < (point(v) - a).dot(direction);
      });
      on.erase(std::unique(on.begin(), on.end()), on.end());
      segments_[s].alive = false;
      int previous = seg.a;
      for (int v : on) {
        segments_.push_back({previous, v, seg.marker, seg.origin, true});
        previous = v;
      }
      segments_.push_back({previous, seg.b, seg.marker, seg.origin, true});
    }
  }

  // Pieces between the same two vertices: one is kept (the first).
  void removeRepeats() {
    std::map<std::pair<int, int>, int> first;
    for (int i = 0; i < static_cast<int>(segments_.size()); ++i) {
      WorkSegment& s = segments_[static_cast<size_t>(i)];
      if (!usable(s)) continue;
      const auto key = std::minmax(s.a, s.b);
      const auto [it, inserted] = first.emplace(std::pair(key.first, key.second), i);
      if (inserted) continue;
      s.alive = false;
      const std::vector<int> pair = origins({it->second, i});
      if (pair.size() == 2 && overlapReported_.count(pair)) continue;  // reported as the overlap
      report(K::RemovedSegment, 0.5 * (point(s.a) + point(s.b)), {s.a, s.b}, pair,
             "it repeated another between the same vertices");
    }
  }

  std::vector<int> degrees() const {
    std::vector<int> degree(vertices_.size(), 0);
    for (const WorkSegment& s : segments_)
      if (usable(s))
        for (int v : {s.a, s.b}) ++degree[static_cast<size_t>(v)];
    return degree;
  }

  // A dead end that the input did not have is what is left of an out-and-back spike once its
  // two sides are one: it is removed back to where it met the rest.
  void removeSpikes() {
    std::vector<int> degree = degrees();
    std::vector<std::vector<int>> at(vertices_.size());
    for (int i = 0; i < static_cast<int>(segments_.size()); ++i)
      if (usable(segments_[static_cast<size_t>(i)]))
        for (int v : {segments_[static_cast<size_t>(i)].a, segments_[static_cast<size_t>(i)].b})
          at[static_cast<size_t>(v)].push_back(i);
    for (int tip = 0; tip < static_cast<int>(vertices_.size()); ++tip) {
      if (degree[static_cast<size_t>(tip)] != 1 || inputDegree_[static_cast<size_t>(tip)] == 1)
        continue;
      std::vector<int> removed;
      int v = tip;
      while (degree[static_cast<size_t>(v)] == 1 &&
             (v == tip || inputDegree_[static_cast<size_t>(v)] != 1)) {
        int s = -1;
        for (int i : at[static_cast<size_t>(v)])
          if (segments_[static_cast<size_t>(i)].alive) s = i;
        if (s < 0) break;
        WorkSegment& seg = segments_[static_cast<size_t>(s)];
        seg.alive = false;
        if (seg.origin >= 0) removed.push_back(seg.origin);
        const int next = seg.a == v ? seg.b : seg.a;
        --degree[static_cast<size_t>(v)];
        --degree[static_cast<size_t>(next)];
        v = next;
      }
      std::sort(removed.begin(), removed.end());
      removed.erase(std::unique(removed.begin(), removed.end()), removed.end());
      report(K::RemovedSpike, point(tip), {tip}, removed,
             "its tip was " + formatNumber((point(tip) - point(v)).norm()) + " from its base " +
                 formatPoint(point(v)));
    }
  }

  // A loop that twists on itself once crosses at one vertex into two cycles of opposite turn.
  // The smaller one, when it is a sliver of the other (area under kLobeFraction of it), is an
  // inverted lobe of the data, not a region: it is removed, and the loop runs through the
  // crossing. (A bowtie's two lobes are alike in size, and both stay.)
  void removeLobes() {
    while (removeLobe()) {
    }
  }
  // Removes one lobe, if there is one (the degrees change with it).
  bool removeLobe() {
    constexpr double kLobeFraction = 1e-4;
    const std::vector<int> degree = degrees();
    std::vector<std::vector<int>> outgoing(vertices_.size());
    for (int i = 0; i < static_cast<int>(segments_.size()); ++i)
      if (usable(segments_[static_cast<size_t>(i)]))
        outgoing[static_cast<size_t>(segments_[static_cast<size_t>(i)].a)].push_back(i);
    // The cycle from x along segment first, following each vertex's one way on; through another
    // crossing, along the piece of the same input segment (the loop as the input ran it). Empty
    // when the way on is not clear.
    auto cycleFrom = [&](int x, int first) {
      std::vector<int> cycle{first};
      for (int v = segments_[static_cast<size_t>(first)].b; v != x;) {
        const auto& next = outgoing[static_cast<size_t>(v)];
        const int origin = segments_[static_cast<size_t>(cycle.back())].origin;
        int on = next.size() == 1 && degree[static_cast<size_t>(v)] == 2 ? next[0] : -1;
        if (next.size() == 2 && degree[static_cast<size_t>(v)] == 4 && origin >= 0)
          for (int i : next)
            if (segments_[static_cast<size_t>(i)].origin == origin) on = i;
        if (on < 0 || cycle.size() > segments_.size()) return std::vector<int>{};
        cycle.push_back(on);
        v = segments_[static_cast<size_t>(on)].b;
      }
      return cycle;
    };
    auto signedArea = [&](const std::vector<int>& cycle) {
      double twice = 0.0;
      for (int i : cycle) {
        const Vec2 &p = point(segments_[static_cast<size_t>(i)].a),
                   &q = point(segments_[static_cast<size_t>(i)].b);
        twice += p.x() * q.y() - q.x() * p.y();
      }
      return 0.5 * twice;
    };
    for (int x = 0; x < static_cast<int>(vertices_.size()); ++x) {
      if (degree[static_cast<size_t>(x)] != 4 || inputDegree_[static_cast<size_t>(x)] >= 4 ||
          outgoing[static_cast<size_t>(x)].size() != 2)
        continue;
      const auto& out = outgoing[static_cast<size_t>(x)];
      std::vector<int> one = cycleFrom(x, out[0]), other = cycleFrom(x, out[1]);
      if (one.empty() || other.empty()) continue;
      double lobe = signedArea(one), rest = signedArea(other);
      if (std::abs(lobe) > std::abs(rest)) {
        std::swap(one, other);
        std::swap(lobe, rest);
      }
      if (!(lobe * rest < 0) || !(std::abs(lobe) < kLobeFraction * std::abs(rest))) continue;
      std::vector<int> inside, removed;
      for (int i : one) {
        WorkSegment& seg = segments_[static_cast<size_t>(i)];
        seg.alive = false;
        if (seg.b != x) inside.push_back(seg.b);
        if (seg.origin >= 0) removed.push_back(seg.origin);
      }
      std::sort(removed.begin(), removed.end());
      removed.erase(std::unique(removed.begin(), removed.end()), removed.end());
      report(K::RemovedLobe, point(x), inside, removed,
             "its area was " + formatNumber(std::abs(lobe)) + ", " +
                 formatNumber(std::abs(lobe / rest)) + " of the rest of its loop");
      return true;
    }
    return false;
  }

  // Loose ends closer than the tolerance, nearest pairs first, joined by a segment.
  void closeGaps() {
    if (!(tolerance_ > 0)) return;
    const std::vector<int> degree = degrees();
    std::vector<int> ends;
    for (int v = 0; v < static_cast<int>(vertices_.size()); ++v)
      if (degree[static_cast<size_t>(v)] == 1) ends.push_back(v);
    std::sort(ends.begin(), ends.end(), [&](int u, int v) { return point(u).x() < point(v).x(); });
    std::vector<std::tuple<double, int, int>> pairs;
    for (size_t i = 0; i < ends.size(); ++i)
      for (size_t j = i + 1;
           j < ends.size() && point(ends[j]).x() - point(ends[i]).x() <= tolerance_; ++j) {
        const double gap = (point(ends[j]) - point(ends[i])).norm();
        if (gap <= tolerance_) pairs.emplace_back(gap, ends[i], ends[j]);
      }
    std::sort(pairs.begin(), pairs.end());
    std::set<std::pair<int, int>> joined;
    for (const WorkSegment& s : segments_)
      if (usable(s)) joined.insert(std::minmax(s.a, s.b));
    std::vector<bool> used(vertices_.size(), false);
    for (const auto& [gap, u, v] : pairs) {
      if (used[static_cast<size_t>(u)] || used[static_cast<size_t>(v)] ||
          joined.count(std::minmax(u, v)))
        continue;
      used[static_cast<size_t>(u)] = used[static_cast<size_t>(v)] = true;
      int marker = 0;
      for (const WorkSegment& s : segments_)
        if (usable(s) && (s.a == u || s.b == u)) marker = s.marker;
      segments_.push_back({u, v, marker, -1, true});
      report(K::ClosedGap, 0.5 * (point(u) + point(v)), {u, v}, {},
             "the gap was " + formatNumber(gap));
    }
  }

  void compactSegments() {
    segments_.erase(std::remove_if(segments_.begin(), segments_.end(),
                                   [](const WorkSegment& s) { return !s.alive; }),
                    segments_.end());
  }

  // The repaired domain: vertices on no segment are dropped unless the input had them so.
  Domain compacted() const {
    const std::vector<int> degree = degrees();
    Domain out;
    out.holes = input_.holes;
    out.regions = input_.regions;
    out.idBase = input_.idBase;
    std::vector<int> newId(vertices_.size(), -1);
    for (size_t v = 0; v < vertices_.size(); ++v) {
      const bool isolatedInInput = static_cast<int>(v) < numInput_ && inputDegree_[v] == 0;
      if (merged_[v] || (degree[v] == 0 && !isolatedInInput)) continue;
      newId[v] = static_cast<int>(out.vertices.size());
      out.vertices.push_back(vertices_[v]);
    }
    const int n = static_cast<int>(vertices_.size());
    for (const WorkSegment& s : segments_) {
      if (!s.alive) continue;
      const bool inRange = s.a >= 0 && s.b >= 0 && s.a < n && s.b < n;
      // A segment with a bad index stays as it was, for validate to report.
      out.segments.push_back({inRange ? newId[static_cast<size_t>(s.a)] : s.a,
                              inRange ? newId[static_cast<size_t>(s.b)] : s.b, s.marker});
    }
    return out;
  }

  const Domain& input_;
  double tolerance_;
  double snap_;  // rounding noise: a billionth of the input's extent
  int numInput_;
  std::vector<DomainVertex> vertices_;
  std::vector<WorkSegment> segments_;
  std::vector<int> inputDegree_;  // segments at the vertex in the input (summed when merged)
  std::vector<bool> merged_;      // merged into a lower id
  std::set<std::vector<int>> overlapReported_;
  std::vector<RepairChange> changes_;
};

}  // namespace

std::string RepairChange::message(int idBase) const {
  auto named = [&](const char* singular, const char* plural, const std::vector<int>& ids) {
    return std::string(ids.size() == 1 ? singular : plural) + " " + formatIdList(ids, idBase);
  };
  const std::string at = formatPoint(point);
  std::string text;
  switch (kind) {
    case Kind::MergedVertices:
      text = "merged " + named("vertex", "vertices", vertices) + " at " + at;
      break;
    case Kind::RemovedSegment:
      text = segments.empty() ? "removed a segment at " + at
                              : "removed " + named("segment", "segments", segments) + " at " + at;
      break;
    case Kind::SplitCrossing:
      text = "split " + named("segment", "segments", segments) + " where they cross at " +
             (vertices.empty() ? at : named("vertex", "vertices", vertices) + " " + at);
      break;
    case Kind::SplitAtVertex:
      text = "split " + named("segment", "segments", segments) + " at " +
             (vertices.empty() ? std::string("a vertex") : named("vertex", "vertices", vertices)) +
             " " + at;
      break;
    case Kind::MergedOverlap:
      text = "merged the overlap of " + named("segment", "segments", segments) + " at " + at;
      break;
    case Kind::RemovedSpike:
      text = "removed a spike" +
             (segments.empty() ? std::string() : " of " + named("segment", "segments", segments)) +
             " at " + at;
      break;
    case Kind::RemovedLobe:
      text = "removed an inverted lobe" +
             (segments.empty() ? std::string() : " of " + named("segment", "segments", segments)) +
             " at " + at;
      break;
    case Kind::ClosedGap:
      text =
          "closed the gap" +
          (vertices.empty() ? std::string() : " between " + named("vertex", "vertices", vertices)) +
          " at " + at;
      break;
  }
  if (!detail.empty()) text += "; " + detail;
  return text;
}

const char* repairKindName(RepairChange::Kind kind) {
  switch (kind) {
    case K::MergedVertices:
      return "merged_vertices";
    case K::RemovedSegment:
      return "removed_segment";
    case K::SplitCrossing:
      return "split_crossing";
    case K::SplitAtVertex:
      return "split_at_vertex";
    case K::MergedOverlap:
      return "merged_overlap";
    case K::RemovedSpike:
      return "removed_spike";
    case K::RemovedLobe:
      return "removed_lobe";
    case K::ClosedGap:
      return "closed_gap";
  }
  return "unknown";
}

RepairResult repairDomain(const Domain& domain, double tolerance) {
  std::vector<DomainIssue> issues = validate(domain);
  if (!hasErrors(issues)) {
    RepairResult result;
    result.domain = domain;
    result.remaining = std::move(issues);
    return result;
  }
  return Repairer(domain, tolerance).run();
}

}  // namespace fm
