#include "core/domain/input_warnings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <span>
#include <string>

namespace fm {

namespace {

using Kind = DomainIssue::Kind;

// Three significant digits: an angle or a ratio a reader takes in at a glance.
std::string roughNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

DomainIssue warning(Kind kind, const Vec2& point, std::vector<int> segments,
                    std::vector<int> vertices, std::string detail) {
  DomainIssue issue;
  issue.kind = kind;
  issue.severity = DomainIssue::Severity::Warning;
  issue.point = point;
  issue.segments = std::move(segments);
  issue.vertices = std::move(vertices);
  issue.detail = std::move(detail);
  return issue;
}

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// The segments listed in the cells of a uniform grid that each one passes through (a
// conservative rasterisation), for the question "which segments come within r of p".
class SegmentGrid {
 public:
  SegmentGrid(const Domain& domain, double cell) : domain_(domain) {
    const BBox box = domain.bounds();
    const Vec2 size = box.size();
    // At most about four million cells, whatever the spread of the lengths.
    constexpr double kMaxCells = 4e6;
    cell_ = std::max(
        {cell, std::sqrt(std::max(size.x(), 1e-300) * std::max(size.y(), 1e-300) / kMaxCells),
         std::max(size.x(), size.y()) / 2048.0, 1e-300});
    origin_ = box.min;
    nx_ = static_cast<int>(size.x() / cell_) + 1;
    ny_ = static_cast<int>(size.y() / cell_) + 1;
    std::vector<std::pair<long long, int>> entries;  // (cell, segment)
    for (int s = 0; s < static_cast<int>(domain.segments.size()); ++s) rasterise(s, entries);
    std::sort(entries.begin(), entries.end());
    entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
    start_.assign(static_cast<size_t>(nx_) * static_cast<size_t>(ny_) + 1, 0);
    for (const auto& [c, s] : entries) ++start_[static_cast<size_t>(c) + 1];
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    items_.reserve(entries.size());
    for (const auto& entry : entries) items_.push_back(entry.second);
  }

  // Calls visit(segment) for every segment in the cells the box meets; a segment may come more
  // than once.
  template <class Visit>
  void visit(const Vec2& lo, const Vec2& hi, Visit&& visit) const {
    const int x0 = column(lo.x()), x1 = column(hi.x()), y0 = row(lo.y()), y1 = row(hi.y());
    for (int j = y0; j <= y1; ++j)
      for (int i = x0; i <= x1; ++i) {
        const size_t c = static_cast<size_t>(j) * static_cast<size_t>(nx_) + static_cast<size_t>(i);
        for (int k = start_[c]; k < start_[c + 1]; ++k) visit(items_[static_cast<size_t>(k)]);
      }
  }

 private:
  int column(double x) const {
    return std::clamp(static_cast<int>(std::floor((x - origin_.x()) / cell_)), 0, nx_ - 1);
  }
  int row(double y) const {
    return std::clamp(static_cast<int>(std::floor((y - origin_.y()) / cell_)), 0, ny_ - 1);
  }

  void rasterise(int s, std::vector<std::pair<long long, int>>& entries) const {
    const Segment& seg = domain_.segments[static_cast<size_t>(s)];
    Vec2 a = domain_.point(seg.a), b = domain_.point(seg.b);
    if (a.x() > b.x()) std::swap(a, b);
    const double slack = 1e-9 * cell_;  // rounding must not drop a cell the segment touches
    const int c0 = column(a.x() - slack), c1 = column(b.x() + slack);
    for (int i = c0; i <= c1; ++i) {
      const double xl = std::max(a.x(), origin_.x() + i * cell_);
      const double xr = std::min(b.x(), origin_.x() + (i + 1) * cell_);
      double yl = a.y(), yr = b.y();
      if (b.x() > a.x()) {
        const double slope = (b.y() - a.y()) / (b.x() - a.x());
        yl = a.y() + slope * (std::clamp(xl, a.x(), b.x()) - a.x());
        yr = a.y() + slope * (std::clamp(xr, a.x(), b.x()) - a.x());
      }
      const int r0 = row(std::min(yl, yr) - slack), r1 = row(std::max(yl, yr) + slack);
      for (int j = r0; j <= r1; ++j) entries.emplace_back(static_cast<long long>(j) * nx_ + i, s);
    }
  }

  const Domain& domain_;
  Vec2 origin_{0, 0};
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_, items_;
};

}  // namespace

std::vector<DomainIssue> inputWarnings(const Domain& domain, const DomainTopology& topology,
                                       const InputWarningLimits& limits) {
  std::vector<DomainIssue> issues;
  const size_t n = domain.vertices.size();
  const auto& segments = domain.segments;
  if (segments.empty()) return issues;
  auto length = [&](int s) {
    const Segment& seg = segments[static_cast<size_t>(s)];
    return (domain.point(seg.b) - domain.point(seg.a)).norm();
  };
  auto other = [&](int s, int v) {
    const Segment& seg = segments[static_cast<size_t>(s)];
    return seg.a == v ? seg.b : seg.a;
  };
  std::vector<int> start(n + 1, 0), incident(2 * segments.size());
  for (const Segment& s : segments) {
    ++start[static_cast<size_t>(s.a) + 1];
    ++start[static_cast<size_t>(s.b) + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int s = 0; s < static_cast<int>(segments.size()); ++s) {
      incident[static_cast<size_t>(
          fill[static_cast<size_t>(segments[static_cast<size_t>(s)].a)]++)] = s;
      incident[static_cast<size_t>(
          fill[static_cast<size_t>(segments[static_cast<size_t>(s)].b)]++)] = s;
    }
  }
  auto around = [&](int v) {
    return std::span<const int>(
        incident.data() + start[static_cast<size_t>(v)],
        static_cast<size_t>(start[static_cast<size_t>(v) + 1] - start[static_cast<size_t>(v)]));
  };

  // Sharp corners of the meshed region, and length jumps, vertex by vertex.
  std::vector<std::pair<double, int>> fan;  // (direction angle, segment) around a vertex
  for (int v = 0; v < static_cast<int>(n); ++v) {
    const std::span<const int> segs = around(v);
    if (segs.size() < 2) continue;
    const Vec2& p = domain.point(v);
    fan.clear();
    for (int s : segs) {
      const Vec2 d = domain.point(other(s, v)) - p;
      fan.emplace_back(std::atan2(d.y(), d.x()), s);
    }
    std::sort(fan.begin(), fan.end());
    for (size_t k = 0; k < fan.size(); ++k) {
      const auto& [from, s] = fan[k];
      const auto& [to, t] = fan[(k + 1) % fan.size()];
      double wedge = to - from;
      if (k + 1 == fan.size()) wedge += 2 * M_PI;
      const double degrees = wedge * 180.0 / M_PI;
      if (!(degrees < limits.minAngleDegrees)) continue;
      // The wedge turns counter-clockwise from s, so it is the face on s's left seen from v.
      const Segment& seg = segments[static_cast<size_t>(s)];
      const int face = topology.segmentFaces[static_cast<size_t>(s)][seg.a == v ? 0 : 1];
      if (face < 0 || !topology.faceMeshed[static_cast<size_t>(face)]) continue;
      issues.push_back(warning(Kind::SmallAngle, p, {s, t}, {v},
                               "the angle is " + roughNumber(degrees) +
                                   " degrees, so triangles there can have no larger one"));
    }
    int shortest = segs[0], longest = segs[0];
    for (int s : segs) {
      if (length(s) < length(shortest)) shortest = s;
      if (length(s) > length(longest)) longest = s;
    }
    const double ratio = length(longest) / length(shortest);
    if (ratio >= limits.lengthJump)
      issues.push_back(warning(Kind::SegmentLengthJump, p, {longest, shortest}, {v},
                               roughNumber(ratio) + " times longer, so the size must jump there"));
  }

  // Vertices near segments they are not part of.
  double total = 0;
  for (int s = 0; s < static_cast<int>(segments.size()); ++s) total += length(s);
  const SegmentGrid grid(domain, total / static_cast<double>(segments.size()));
  std::vector<int> seen(segments.size(), -1);
  std::vector<int> neighbours;
  for (int v = 0; v < static_cast<int>(n); ++v) {
    const std::span<const int> segs = around(v);
    if (segs.empty()) continue;
    double spacing = 0;
    neighbours.clear();
    for (int s : segs) {
      spacing += length(s);
      neighbours.push_back(other(s, v));
    }
    spacing /= static_cast<double>(segs.size());
    const double reach = limits.nearFraction * spacing;
    const Vec2& p = domain.point(v);
    int nearest = -1;
    double nearestDistance = std::numeric_limits<double>::infinity();
    grid.visit(p - Vec2(reach, reach), p + Vec2(reach, reach), [&](int s) {
      if (seen[static_cast<size_t>(s)] == v) return;
      seen[static_cast<size_t>(s)] = v;
      const Segment& seg = segments[static_cast<size_t>(s)];
      for (int end : {seg.a, seg.b})
        if (end == v || std::find(neighbours.begin(), neighbours.end(), end) != neighbours.end())
          return;  // a corner at v or at a vertex next to it: the angle warning's case
      const double d = distanceToSegment(p, domain.point(seg.a), domain.point(seg.b));
      if (d < reach && d < nearestDistance) {
        nearest = s;
        nearestDistance = d;
      }
    });
    if (nearest >= 0)
      issues.push_back(warning(Kind::VertexNearSegment, p, {nearest}, {v},
                               "it is " + roughNumber(nearestDistance) + " away, under " +
                                   roughNumber(limits.nearFraction) + " of its spacing " +
                                   roughNumber(spacing) + ", so triangles between them are flat"));
  }
  return issues;
}

}  // namespace fm
