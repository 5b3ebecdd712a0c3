#include "core/front/front_check.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

#include "core/geometry/bbox.h"
#include "core/geometry/predicates.h"

namespace fm {

namespace {

std::string edgeName(const DirectedEdge& e) {
  return std::to_string(e.first) + "->" + std::to_string(e.second);
}

// Whether two front edges meet where a valid front's edges never do: anywhere at all when they
// share no node, along a common stretch when they share one.
bool badlyMeet(const std::vector<Vec2>& points, const DirectedEdge& e, const DirectedEdge& f) {
  const int shared =
      (e.first == f.first) + (e.first == f.second) + (e.second == f.first) + (e.second == f.second);
  if (shared == 2) return false;  // the same edge or its twin
  const Vec2& a = points[static_cast<size_t>(e.first)];
  const Vec2& b = points[static_cast<size_t>(e.second)];
  const Vec2& c = points[static_cast<size_t>(f.first)];
  const Vec2& d = points[static_cast<size_t>(f.second)];
  const SegmentRelation relation = classifySegments(a, b, c, d);
  if (shared == 1) return relation == SegmentRelation::CollinearOverlap;
  return relation != SegmentRelation::Disjoint;
}

FrontProblem crossing(const std::vector<Vec2>& points, const DirectedEdge& e,
                      const DirectedEdge& f) {
  FrontProblem p;
  p.kind = FrontProblem::Kind::CrossingEdges;
  p.message = "front edges " + edgeName(e) + " and " + edgeName(f) + " cross";
  p.edges = {e, f};
  p.vertices = {e.first, e.second, f.first, f.second};
  const Vec2& a = points[static_cast<size_t>(e.first)];
  const Vec2& b = points[static_cast<size_t>(e.second)];
  const Vec2& c = points[static_cast<size_t>(f.first)];
  const Vec2& d = points[static_cast<size_t>(f.second)];
  // Where the lines meet, or the middle of the four ends when they are parallel.
  const Vec2 r = b - a, s = d - c;
  const double denominator = r.x() * s.y() - r.y() * s.x();
  p.where = denominator != 0
                ? Vec2(a + r * (((c - a).x() * s.y() - (c - a).y() * s.x()) / denominator))
                : Vec2(0.25 * (a + b + c + d));
  return p;
}

FrontProblem unbalanced(const std::vector<Vec2>& points, int v, int out, int in) {
  FrontProblem p;
  p.kind = FrontProblem::Kind::UnbalancedNode;
  p.message = "front node " + std::to_string(v) + " has " + std::to_string(out) + " outgoing and " +
              std::to_string(in) + " incoming edges";
  p.vertices = {v};
  p.where = points[static_cast<size_t>(v)];
  return p;
}

bool validEdge(const std::vector<Vec2>& points, const DirectedEdge& e) {
  const int n = static_cast<int>(points.size());
  return e.first >= 0 && e.second >= 0 && e.first < n && e.second < n;
}

}  // namespace

const char* frontProblemName(FrontProblem::Kind kind) {
  switch (kind) {
    case FrontProblem::Kind::CrossingEdges:
      return "crossing edges";
    case FrontProblem::Kind::UnbalancedNode:
      return "unbalanced node";
    case FrontProblem::Kind::Fallback:
      return "fallback";
    case FrontProblem::Kind::Stalled:
      return "stalled";
  }
  return "unknown";
}

std::vector<FrontProblem> checkFront(const std::vector<Vec2>& points,
                                     const std::vector<DirectedEdge>& edges) {
  std::vector<FrontProblem> problems;
  std::vector<DirectedEdge> valid;
  valid.reserve(edges.size());
  BBox box;
  double length = 0.0;
  for (const DirectedEdge& e : edges) {
    if (!validEdge(points, e)) continue;
    valid.push_back(e);
    const Vec2& a = points[static_cast<size_t>(e.first)];
    const Vec2& b = points[static_cast<size_t>(e.second)];
    box.extend(a);
    box.extend(b);
    length += (b - a).norm();
  }
  if (!valid.empty()) {
    // Buckets about two mean edge lengths wide, at most ~4 per edge along each axis.
    const double mean = length / static_cast<double>(valid.size());
    const double side = std::max({2.0 * mean, 1e-300, box.diagonal() / 4096.0});
    std::unordered_map<std::uint64_t, std::vector<int>> buckets;
    auto cell = [&](double v, double origin) {
      return static_cast<std::int64_t>(std::floor((v - origin) / side));
    };
    for (size_t i = 0; i < valid.size(); ++i) {
      const Vec2& a = points[static_cast<size_t>(valid[i].first)];
      const Vec2& b = points[static_cast<size_t>(valid[i].second)];
      const Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
      for (std::int64_t x = cell(lo.x(), box.min.x()); x <= cell(hi.x(), box.min.x()); ++x)
        for (std::int64_t y = cell(lo.y(), box.min.y()); y <= cell(hi.y(), box.min.y()); ++y)
          buckets[(static_cast<std::uint64_t>(x) << 32) ^ static_cast<std::uint32_t>(y)].push_back(
              static_cast<int>(i));
    }
    std::set<std::pair<int, int>> reported;
    for (const auto& [key, items] : buckets)
      for (size_t i = 0; i < items.size(); ++i)
        for (size_t j = i + 1; j < items.size(); ++j) {
          const int e = std::min(items[i], items[j]), f = std::max(items[i], items[j]);
          if (reported.count({e, f}) ||
              !badlyMeet(points, valid[static_cast<size_t>(e)], valid[static_cast<size_t>(f)]))
            continue;
          reported.insert({e, f});
          problems.push_back(
              crossing(points, valid[static_cast<size_t>(e)], valid[static_cast<size_t>(f)]));
        }
    // Buckets come in hash order: report in edge order, so the list is reproducible.
    std::sort(problems.begin(), problems.end(),
              [](const FrontProblem& x, const FrontProblem& y) { return x.edges < y.edges; });
  }
  std::vector<int> out(points.size(), 0), in(points.size(), 0);
  for (const DirectedEdge& e : valid) {
    ++out[static_cast<size_t>(e.first)];
    ++in[static_cast<size_t>(e.second)];
  }
  for (size_t v = 0; v < points.size(); ++v)
    if (out[v] != in[v]) problems.push_back(unbalanced(points, static_cast<int>(v), out[v], in[v]));
  return problems;
}

std::vector<FrontProblem> checkStep(const std::vector<Vec2>& points, const Front& front,
                                    const FrontStep& step) {
  std::vector<FrontProblem> problems;
  std::vector<DirectedEdge> added;
  for (const DirectedEdge& e : step.added)
    if (validEdge(points, e)) added.push_back(e);
  const std::array<int, 3>& corners = step.triangle;
  std::array<int, 3> in{0, 0, 0};
  for (int id = 0; id < front.idLimit(); ++id) {
    const Front::Edge& edge = front.edge(id);
    if (!edge.alive) continue;
    for (size_t k = 0; k < 3; ++k)
      if (edge.b == corners[k]) ++in[k];
    const DirectedEdge e{edge.a, edge.b};
    if (!validEdge(points, e)) continue;
    for (const DirectedEdge& f : added)
      if (e != f && badlyMeet(points, e, f)) problems.push_back(crossing(points, f, e));
  }
  for (size_t k = 0; k < 3; ++k) {
    const int v = corners[k];
    if (v < 0 || (k > 0 && (v == corners[0] || (k > 1 && v == corners[1])))) continue;
    int out = 0;
    for (int e = front.firstOut(v); e >= 0; e = front.edge(e).nextOut) ++out;
    if (out != in[k]) problems.push_back(unbalanced(points, v, out, in[k]));
  }
  if (step.fallback) {
    FrontProblem p;
    p.kind = FrontProblem::Kind::Fallback;
    p.message = "no candidate in the grown ball was valid for edge " + edgeName(step.base) +
                ": the constrained-Delaunay fallback chose vertex " + std::to_string(step.chosen);
    p.vertices = {step.base.first, step.base.second, step.chosen};
    p.edges = {step.base};
    p.where = step.apex;
    problems.push_back(std::move(p));
  }
  for (FrontProblem& p : problems) p.step = step.step;
  return problems;
}

FrontProblem stalledProblem(const OperationError& error, std::int64_t step) {
  FrontProblem p;
  p.kind = FrontProblem::Kind::Stalled;
  p.message = error.message;
  p.where = error.where;
  p.vertices = error.vertices;
  if (error.vertices.size() == 2) p.edges = {{error.vertices[0], error.vertices[1]}};
  p.step = step;
  return p;
}

}  // namespace fm
