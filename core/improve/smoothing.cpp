#include "core/improve/smoothing.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/geometry/predicates.h"
#include "core/quality/quality_stats.h"
#include "core/quality/triangle_quality.h"

namespace fm {

namespace {

// Calls f(neighbour) once for every neighbour of v: the `next` corners cover a closed fan; an
// open fan (a boundary vertex) adds the one `prev` corner that is nobody's `next`.
template <class F>
void forEachNeighbour(std::span<const VertexStars::Corner> star, bool openFan, F&& f) {
  for (const VertexStars::Corner& c : star) f(c.next);
  if (!openFan) return;
  for (const VertexStars::Corner& c : star) {
    const bool isNext = std::any_of(star.begin(), star.end(),
                                    [&](const VertexStars::Corner& o) { return o.next == c.prev; });
    if (!isNext) f(c.prev);
  }
}

// Gradient of the signed radius ratio of (p, q, r) with respect to p.
Vec2 radiusRatioGradient(const Vec2& p, const Vec2& q, const Vec2& r, double rho) {
  const Vec2 areaGradient = 0.5 * Vec2(q.y() - r.y(), r.x() - q.x());
  const double area = signedArea(p, q, r);
  if (area == 0.0) return areaGradient;  // degenerate: any direction that opens it up
  const Vec2 pq = p - q, pr = p - r;
  const double lq = pq.norm(), lr = pr.norm(), lqr = (q - r).norm();
  if (lq == 0.0 || lr == 0.0) return Vec2::Zero();
  const double perimeter = lq + lr + lqr;
  const Vec2 logGradient =
      2.0 * areaGradient / area - pq / (lq * lq) - pr / (lr * lr) - (pq / lq + pr / lr) / perimeter;
  return rho * logGradient;
}

// The element of least norm in the convex hull of the gradients: the steepest ascent direction
// of their minimum (zero when the point is stationary for it). Two dimensions need only the
// points, the segments and the triangles of the hull.
Vec2 leastNormInHull(const std::vector<Vec2>& g) {
  Vec2 best = g[0];
  for (const Vec2& v : g)
    if (v.squaredNorm() < best.squaredNorm()) best = v;
  const size_t m = g.size();
  for (size_t i = 0; i < m; ++i)
    for (size_t j = i + 1; j < m; ++j) {
      const Vec2 e = g[j] - g[i];
      const double ee = e.squaredNorm();
      if (ee <= 0) continue;
      const double t = -g[i].dot(e) / ee;
      if (t <= 0 || t >= 1) continue;
      const Vec2 c = g[i] + t * e;
      if (c.squaredNorm() < best.squaredNorm()) best = c;
    }
  const Vec2 origin = Vec2::Zero();
  for (size_t i = 0; i < m; ++i)
    for (size_t j = i + 1; j < m; ++j)
      for (size_t k = j + 1; k < m; ++k) {
        const double s0 = cross(g[i], g[j], origin), s1 = cross(g[j], g[k], origin),
                     s2 = cross(g[k], g[i], origin);
        if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) return Vec2::Zero();
      }
  return best;
}

}  // namespace

std::string_view smoothingMethodName(SmoothingMethod m) {
  switch (m) {
    case SmoothingMethod::Laplace:
      return "laplace";
    case SmoothingMethod::Smart:
      return "smart";
    case SmoothingMethod::Weighted:
      return "weighted";
    case SmoothingMethod::Optimize:
      return "optimize";
    case SmoothingMethod::Spring:
      return "spring";
  }
  return "unknown";
}

std::optional<SmoothingMethod> parseSmoothingMethod(std::string_view name) {
  for (SmoothingMethod m :
       {SmoothingMethod::Laplace, SmoothingMethod::Smart, SmoothingMethod::Weighted,
        SmoothingMethod::Optimize, SmoothingMethod::Spring})
    if (smoothingMethodName(m) == name) return m;
  return std::nullopt;
}

namespace {

// Reorders a sweep's vertices (given in increasing id) so that a move never depends on one
// after it in the same level: the level of a vertex is one more than the highest level of its
// listed neighbours of lower id (0 without any). Stepping the new order visits each vertex
// with the same neighbours moved as the id order does, so it moves each one the same way; within
// a level no two are neighbours. Returns the level of each position; vertices becomes sorted by
// (level, id).
std::vector<int> levelsOf(const VertexStars& stars, std::vector<int>& vertices) {
  std::vector<int> level(static_cast<size_t>(stars.numVertices()), -1);
  int levels = 0;
  for (int v : vertices) {
    int l = 0;
    for (const VertexStars::Corner& c : stars.star(v))
      for (int w : {c.next, c.prev})
        if (w < v) l = std::max(l, level[static_cast<size_t>(w)] + 1);
    level[static_cast<size_t>(v)] = l;
    levels = std::max(levels, l + 1);
  }
  std::vector<int> start(static_cast<size_t>(levels) + 1, 0);
  for (int v : vertices) ++start[static_cast<size_t>(level[static_cast<size_t>(v)]) + 1];
  for (size_t l = 0; l < static_cast<size_t>(levels); ++l) start[l + 1] += start[l];
  std::vector<int> sorted(vertices.size()), levelAt(vertices.size());
  for (int v : vertices) {
    const size_t l = static_cast<size_t>(level[static_cast<size_t>(v)]);
    levelAt[static_cast<size_t>(start[l])] = static_cast<int>(l);
    sorted[static_cast<size_t>(start[l]++)] = v;
  }
  vertices = std::move(sorted);
  return levelAt;
}

TriMesh withAdjacency(TriMesh mesh) {
  if (!mesh.hasAdjacency()) mesh.buildAdjacency();
  return mesh;
}

}  // namespace

Smoothing::Smoothing(TriMesh mesh, const SmoothingOptions& options)
    : mesh_(withAdjacency(std::move(mesh))), options_(options) {
  auto plan = std::make_shared<Plan>(
      Plan{VertexStars(mesh_), VertexMobility(mesh_, options.boundary), {}, {}, {}, {}});
  const size_t n = static_cast<size_t>(mesh_.numPoints());
  plan->canMove.assign(n, 0);
  for (int v = 0; v < mesh_.numPoints(); ++v)
    plan->canMove[static_cast<size_t>(v)] = plan->mobility.movable(v) ? 1 : 0;
  for (int v : options.pinned)
    if (v >= 0 && v < mesh_.numPoints()) plan->canMove[static_cast<size_t>(v)] = 0;
  focused_ = options_.focusBelow > 0;
  if (focused_) {
    const std::vector<char> poor = trianglesBelow(mesh_, options_.focusBelow);
    std::vector<char> listed(n, 0);
    for (size_t t = 0; t < poor.size(); ++t)
      if (poor[t])
        for (int v : mesh_.triangles[t]) listed[static_cast<size_t>(v)] = 1;
    for (int v = 0; v < mesh_.numPoints(); ++v)
      if (listed[static_cast<size_t>(v)] && plan->canMove[static_cast<size_t>(v)])
        plan->order.push_back(v);
  } else {
    for (int v = 0; v < mesh_.numPoints(); ++v)
      if (plan->canMove[static_cast<size_t>(v)]) plan->order.push_back(v);
  }
  plan->levels = levelsOf(plan->stars, plan->order);
  if (focused_) {
    focusOrder_ = plan->order;
    focusLevels_ = plan->levels;
  }
  done_ = plan->order.empty() || options_.iterations <= 0;

  if (options_.method == SmoothingMethod::Spring) {
    velocity_.assign(static_cast<size_t>(mesh_.numPoints()), Vec2::Zero());
    plan->targetSize.assign(static_cast<size_t>(mesh_.numPoints()), options_.spring.restLength);
    for (int v = 0; v < mesh_.numPoints(); ++v) {
      double& h = plan->targetSize[static_cast<size_t>(v)];
      if (options_.spring.targetSize) {
        h = options_.spring.targetSize(mesh_.point(v));
      } else if (h <= 0) {
        double sum = 0;
        int count = 0;
        forEachNeighbour(plan->stars.star(v), plan->mobility.kind(v) != VertexMobility::Kind::Free,
                         [&](int w) {
                           sum += (mesh_.point(w) - mesh_.point(v)).norm();
                           ++count;
                         });
        h = count > 0 ? sum / count : 0.0;
      }
    }
  }
  plan_ = std::move(plan);
}

double Smoothing::progress() const {
  if (done_) return 1.0;
  const double withinSweep =
      static_cast<double>(cursor_) / static_cast<double>(std::max<size_t>(1, order().size()));
  return (sweep_ + withinSweep) / options_.iterations;
}

double Smoothing::worstQuality(int v, const Vec2& at) const {
  double worst = std::numeric_limits<double>::infinity();
  for (const VertexStars::Corner& c : plan_->stars.star(v))
    worst = std::min(worst, radiusRatio(at, mesh_.point(c.next), mesh_.point(c.prev)));
  return worst;
}

bool Smoothing::worstAtLeast(int v, const Vec2& at, double bound) const {
  // The same answer as the minimum's: a NaN value is never below the bound, as std::min skips it.
  for (const VertexStars::Corner& c : plan_->stars.star(v))
    if (radiusRatio(at, mesh_.point(c.next), mesh_.point(c.prev)) < bound) return false;
  return true;
}

bool Smoothing::keepsOrientation(int v, const Vec2& at) const {
  const Vec2& from = mesh_.point(v);
  for (const VertexStars::Corner& c : plan_->stars.star(v)) {
    const Vec2& q = mesh_.point(c.next);
    const Vec2& r = mesh_.point(c.prev);
    if (orient2d(at, q, r) <= 0 && orient2d(from, q, r) > 0) return false;
  }
  return true;
}

Vec2 Smoothing::laplaceTarget(int v) const {
  Vec2 sum = Vec2::Zero();
  int count = 0;
  forEachNeighbour(plan_->stars.star(v), plan_->mobility.kind(v) != VertexMobility::Kind::Free,
                   [&](int w) {
                     sum += mesh_.point(w);
                     ++count;
                   });
  return sum / count;
}

Vec2 Smoothing::weightedTarget(int v) const {
  // The centroid of the incidence polygon: its triangles' centroids weighted by their areas.
  // It does not depend on where v is while the triangles are counter-clockwise.
  Vec2 sum = Vec2::Zero();
  double weights = 0.0;
  const Vec2& x = mesh_.point(v);
  for (const VertexStars::Corner& c : plan_->stars.star(v)) {
    const Vec2& q = mesh_.point(c.next);
    const Vec2& r = mesh_.point(c.prev);
    const double a = signedArea(x, q, r);
    sum += a * (x + q + r) / 3.0;
    weights += a;
  }
  return weights > 0 ? Vec2(sum / weights) : laplaceTarget(v);
}

Vec2 Smoothing::springTarget(int v) {
  const Vec2& x = mesh_.point(v);
  const double hv = plan_->targetSize[static_cast<size_t>(v)];
  Vec2 force = Vec2::Zero();
  forEachNeighbour(
      plan_->stars.star(v), plan_->mobility.kind(v) != VertexMobility::Kind::Free, [&](int w) {
        const Vec2 d = mesh_.point(w) - x;
        const double length = d.norm();
        if (length <= 0) return;
        const double rest = 0.5 * (hv + plan_->targetSize[static_cast<size_t>(w)]);
        force += (length - rest) / length * d;  // unit stiffness: tension pulls, compression pushes
      });
  Vec2& velocity = velocity_[static_cast<size_t>(v)];
  if (plan_->mobility.kind(v) == VertexMobility::Kind::Sliding)
    force = plan_->mobility.alongLine(v, force);
  velocity = (1.0 - options_.spring.damping) * velocity + options_.spring.timeStep * force;
  return x + options_.spring.timeStep * velocity;
}

Vec2 Smoothing::optimizedPosition(int v) const {
  const auto star = plan_->stars.star(v);
  const bool sliding = plan_->mobility.kind(v) == VertexMobility::Kind::Sliding;
  auto place = [&](const Vec2& p) {
    return sliding ? plan_->mobility.projectOntoLine(v, p, mesh_.points) : p;
  };
  Vec2 x = mesh_.point(v);
  double f = worstQuality(v, x);
  // The Laplace point is a cheap first guess that often lands near the optimum.
  const Vec2 guess = place(laplaceTarget(v));
  if (const double fg = worstQuality(v, guess); fg > f) {
    x = guess;
    f = fg;
  }
  double shortestEdge = std::numeric_limits<double>::infinity();
  for (const VertexStars::Corner& c : star)
    shortestEdge = std::min(shortestEdge, (mesh_.point(c.next) - x).norm());

  std::vector<double>& rho = scratchRho_;
  std::vector<Vec2>& gradient = scratchGradient_;
  std::vector<Vec2>& active = scratchActive_;
  for (int step = 0; step < options_.ascentSteps; ++step) {
    rho.clear();
    gradient.clear();
    active.clear();
    for (const VertexStars::Corner& c : star) {
      const Vec2& q = mesh_.point(c.next);
      const Vec2& r = mesh_.point(c.prev);
      const double value = radiusRatio(x, q, r);
      Vec2 g = radiusRatioGradient(x, q, r, value);
      if (sliding) g = plan_->mobility.alongLine(v, g);
      rho.push_back(value);
      gradient.push_back(g);
    }
    const double activeBand = 1e-3 * std::abs(f) + 1e-9;
    for (size_t i = 0; i < rho.size(); ++i)
      if (rho[i] <= f + activeBand) active.push_back(gradient[i]);
    const Vec2 d = leastNormInHull(active);
    const double dd = d.squaredNorm();
    if (!(dd > 0)) break;
    // First guess of the step: where the linear model of another triangle meets the active ones.
    double alpha = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < rho.size(); ++i) {
      if (rho[i] <= f + activeBand) continue;
      const double closing = dd - gradient[i].dot(d);
      if (closing > 0) alpha = std::min(alpha, (rho[i] - f) / closing);
    }
    alpha = std::min(alpha, 0.25 * shortestEdge / std::sqrt(dd));
    bool improved = false;
    for (int halving = 0; halving < 16 && !improved; ++halving, alpha *= 0.5) {
      const Vec2 trial = place(x + alpha * d);
      const double ft = worstQuality(v, trial);
      if (ft > f) {
        x = trial;
        f = ft;
        improved = true;
      }
    }
    if (!improved) break;
  }
  return x;
}

bool Smoothing::parallelSafe() const {
  return options_.method == SmoothingMethod::Laplace || options_.method == SmoothingMethod::Smart ||
         options_.method == SmoothingMethod::Weighted;
}

double Smoothing::relativeMove2(int v, const Vec2& to) const {
  const Vec2& from = mesh_.point(v);
  double meanSquaredEdge = 0;
  const auto star = plan_->stars.star(v);
  for (const VertexStars::Corner& c : star)
    meanSquaredEdge += (mesh_.point(c.next) - from).squaredNorm();
  meanSquaredEdge /= static_cast<double>(star.size());
  return meanSquaredEdge > 0 ? (to - from).squaredNorm() / meanSquaredEdge : 0.0;
}

Smoothing::Trial Smoothing::trialReadOnly(int v) const {
  const Vec2& from = mesh_.point(v);
  const bool sliding = plan_->mobility.kind(v) == VertexMobility::Kind::Sliding;
  auto place = [&](const Vec2& p) {
    return sliding ? plan_->mobility.projectOntoLine(v, p, mesh_.points) : p;
  };
  Trial t{from, false, 0.0};
  switch (options_.method) {
    case SmoothingMethod::Laplace:
      t.to = place(laplaceTarget(v));
      t.accepted = true;
      break;
    case SmoothingMethod::Smart: {
      const Vec2 target = place(laplaceTarget(v));
      // A vertex at its target already (most of a settled mesh is, to the last bit) would try
      // `from` itself, which keeps its worst quality and its orientation: no move, accepted.
      if (target == from) {
        t.accepted = true;
        break;
      }
      const double before = worstQuality(v, from);
      for (double fraction : {1.0, 0.5, 0.25}) {
        const Vec2 at = from + fraction * (target - from);
        if (worstAtLeast(v, at, before) && keepsOrientation(v, at)) {
          t.to = at;
          t.accepted = true;
          break;
        }
      }
      break;
    }
    case SmoothingMethod::Weighted:
      t.to = place(weightedTarget(v));
      t.accepted = keepsOrientation(v, t.to);
      break;
    case SmoothingMethod::Optimize:
    case SmoothingMethod::Spring:
      break;  // trial() makes these
  }
  if (t.accepted && t.to != from) t.relativeMove2 = relativeMove2(v, t.to);
  return t;
}

Smoothing::Trial Smoothing::trial(int v) {
  if (parallelSafe()) return trialReadOnly(v);
  const Vec2 from = mesh_.point(v);
  const bool sliding = plan_->mobility.kind(v) == VertexMobility::Kind::Sliding;
  Trial t{from, false, 0.0};
  if (options_.method == SmoothingMethod::Optimize) {
    t.to = optimizedPosition(v);
    t.accepted = keepsOrientation(v, t.to);
  } else {  // Spring
    const Vec2 target = springTarget(v);
    t.to = sliding ? plan_->mobility.projectOntoLine(v, target, mesh_.points) : target;
    const double before = worstQuality(v, from);
    t.accepted = keepsOrientation(v, t.to) &&
                 worstAtLeast(v, t.to, std::min(before, options_.spring.qualityFloor));
    if (!t.accepted) velocity_[static_cast<size_t>(v)] = Vec2::Zero();
  }
  if (t.accepted && t.to != from) t.relativeMove2 = relativeMove2(v, t.to);
  return t;
}

void Smoothing::apply(int v, const Trial& t) {
  if (t.accepted && t.to != mesh_.point(v)) {
    sweepMaxMove_ = std::max(sweepMaxMove_, t.relativeMove2);
    mesh_.points[static_cast<size_t>(v)] = t.to;
    ++counts_.moves;
    if (focused_) movedInSweep_.push_back(v);
  } else if (!t.accepted) {
    ++counts_.rejectedMoves;
  }
}

StepEvent Smoothing::step() {
  const int v = order()[cursor_];
  const Vec2 from = mesh_.point(v);
  const Trial t = trial(v);
  apply(v, t);
  const bool moved = t.accepted && t.to != from;
  VertexMove move{v, from, moved ? t.to : from, moved};
  if (++cursor_ == order().size()) finishSweep();
  return move;
}

std::int64_t Smoothing::stepMany(std::int64_t limit) {
  if (done_ || limit <= 0) return 0;
  const std::vector<int>& list = order();
  const std::vector<int>& levels = focused_ ? focusLevels_ : plan_->levels;
  const size_t begin = cursor_;
  size_t end = begin;
  while (end < list.size() && static_cast<std::int64_t>(end - begin) < limit &&
         levels[end] == levels[begin])
    ++end;
  const size_t count = end - begin;
  constexpr size_t kParallelMin = 128;
  if (!parallelSafe() || count < kParallelMin) {
    for (size_t i = 0; i < count; ++i) step();
    return static_cast<std::int64_t>(count);
  }
  // No two vertices of a level are neighbours: each trial reads positions no other one of the
  // level changes, so they are made at once and applied in order, as steps would.
  std::vector<Trial> trials(count);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, count, 64),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i < r.end(); ++i)
                        trials[i] = trialReadOnly(list[begin + i]);
                    });
  for (size_t i = 0; i < count; ++i) apply(list[begin + i], trials[i]);
  cursor_ = end;
  if (cursor_ == list.size()) finishSweep();
  return static_cast<std::int64_t>(count);
}

void Smoothing::finishSweep() {
  cursor_ = 0;
  ++sweep_;
  ++counts_.sweeps;
  if (sweep_ >= options_.iterations || std::sqrt(sweepMaxMove_) <= options_.tolerance) done_ = true;
  sweepMaxMove_ = 0.0;
  if (focused_ && !done_) {
    // The next sweep: the movable corners of the poor triangles around what this one moved.
    std::vector<int> next;
    for (int v : movedInSweep_)
      for (const VertexStars::Corner& c : plan_->stars.star(v))
        if (radiusRatio(mesh_.point(v), mesh_.point(c.next), mesh_.point(c.prev)) <
            options_.focusBelow)
          for (int w : {v, c.next, c.prev})
            if (plan_->canMove[static_cast<size_t>(w)]) next.push_back(w);
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    focusLevels_ = levelsOf(plan_->stars, next);
    focusOrder_ = std::move(next);
    done_ = focusOrder_.empty();
  }
  movedInSweep_.clear();
}

}  // namespace fm
