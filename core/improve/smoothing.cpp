#include "core/improve/smoothing.h"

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

TriMesh withAdjacency(TriMesh mesh) {
  if (!mesh.hasAdjacency()) mesh.buildAdjacency();
  return mesh;
}

}  // namespace

Smoothing::Smoothing(TriMesh mesh, const SmoothingOptions& options)
    : mesh_(withAdjacency(std::move(mesh))), options_(options) {
  auto plan = std::make_shared<Plan>(
      Plan{VertexStars(mesh_), VertexMobility(mesh_, options.boundary), {}, {}, {}});
  plan->canMove.assign(static_cast<size_t>(mesh_.numPoints()), 0);
  for (int v = 0; v < mesh_.numPoints(); ++v)
    plan->canMove[static_cast<size_t>(v)] = plan->mobility.movable(v) ? 1 : 0;
  for (int v : options.pinned)
    if (v >= 0 && v < mesh_.numPoints()) plan->canMove[static_cast<size_t>(v)] = 0;
  focused_ = options_.focusBelow > 0;
  if (focused_) {
    const std::vector<char> poor = trianglesBelow(mesh_, options_.focusBelow);
    std::vector<char> listed(static_cast<size_t>(mesh_.numPoints()), 0);
    for (size_t t = 0; t < poor.size(); ++t)
      if (poor[t])
        for (int v : mesh_.triangles[t]) listed[static_cast<size_t>(v)] = 1;
    for (int v = 0; v < mesh_.numPoints(); ++v)
      if (listed[static_cast<size_t>(v)] && plan->canMove[static_cast<size_t>(v)])
        plan->order.push_back(v);
    focusOrder_ = plan->order;
  } else {
    for (int v = 0; v < mesh_.numPoints(); ++v)
      if (plan->canMove[static_cast<size_t>(v)]) plan->order.push_back(v);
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

StepEvent Smoothing::step() {
  const int v = order()[cursor_];
  const Vec2 from = mesh_.point(v);
  const bool sliding = plan_->mobility.kind(v) == VertexMobility::Kind::Sliding;
  auto place = [&](const Vec2& p) {
    return sliding ? plan_->mobility.projectOntoLine(v, p, mesh_.points) : p;
  };

  Vec2 to = from;
  bool accepted = false;
  switch (options_.method) {
    case SmoothingMethod::Laplace:
      to = place(laplaceTarget(v));
      accepted = true;
      break;
    case SmoothingMethod::Smart: {
      const Vec2 target = place(laplaceTarget(v));
      const double before = worstQuality(v, from);
      for (double fraction : {1.0, 0.5, 0.25}) {
        const Vec2 trial = from + fraction * (target - from);
        if (worstAtLeast(v, trial, before) && keepsOrientation(v, trial)) {
          to = trial;
          accepted = true;
          break;
        }
      }
      break;
    }
    case SmoothingMethod::Weighted:
      to = place(weightedTarget(v));
      accepted = keepsOrientation(v, to);
      break;
    case SmoothingMethod::Optimize:
      to = optimizedPosition(v);
      accepted = keepsOrientation(v, to);
      break;
    case SmoothingMethod::Spring: {
      to = place(springTarget(v));
      const double before = worstQuality(v, from);
      accepted = keepsOrientation(v, to) &&
                 worstAtLeast(v, to, std::min(before, options_.spring.qualityFloor));
      if (!accepted) velocity_[static_cast<size_t>(v)] = Vec2::Zero();
      break;
    }
  }

  VertexMove move{v, from, from, false};
  if (accepted && to != from) {
    double meanSquaredEdge = 0;
    const auto star = plan_->stars.star(v);
    for (const VertexStars::Corner& c : star)
      meanSquaredEdge += (mesh_.point(c.next) - from).squaredNorm();
    meanSquaredEdge /= static_cast<double>(star.size());
    if (meanSquaredEdge > 0)
      sweepMaxMove_ = std::max(sweepMaxMove_, (to - from).squaredNorm() / meanSquaredEdge);
    mesh_.points[static_cast<size_t>(v)] = to;
    move.to = to;
    move.accepted = true;
    ++counts_.moves;
    if (focused_) movedInSweep_.push_back(v);
  } else if (!accepted) {
    ++counts_.rejectedMoves;
  }

  if (++cursor_ == order().size()) finishSweep();
  return move;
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
    focusOrder_ = std::move(next);
    done_ = focusOrder_.empty();
  }
  movedInSweep_.clear();
}

}  // namespace fm
