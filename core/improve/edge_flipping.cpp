#include "core/improve/edge_flipping.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/geometry/predicates.h"
#include "core/quality/quality_stats.h"
#include "core/quality/triangle_quality.h"

namespace fm {

namespace {

// The cosines of the angles of a triangle from its squared side lengths (each opposite the
// corner whose cosine is at the same index).
std::array<double, 3> cosines(double s0, double s1, double s2) {
  return {(s1 + s2 - s0) / (2.0 * std::sqrt(s1 * s2)), (s2 + s0 - s1) / (2.0 * std::sqrt(s2 * s0)),
          (s0 + s1 - s2) / (2.0 * std::sqrt(s0 * s1))};
}

// The angle cosines of the quad's current pair (c, a, b) + (d, b, a) and of the flipped pair
// (c, a, d) + (d, b, c).
struct QuadCosines {
  std::array<double, 6> current, flipped;
};

QuadCosines quadCosines(const TriMesh& mesh, const EdgeQuad& q) {
  const Vec2& a = mesh.point(q.a);
  const Vec2& b = mesh.point(q.b);
  const Vec2& c = mesh.point(q.c);
  const Vec2& d = mesh.point(q.d);
  const double ab = (a - b).squaredNorm(), cd = (c - d).squaredNorm();
  const double bc = (b - c).squaredNorm(), ca = (c - a).squaredNorm();
  const double ad = (a - d).squaredNorm(), db = (d - b).squaredNorm();
  const auto t0 = cosines(ab, bc, ca), t1 = cosines(ab, ad, db);
  const auto f0 = cosines(ad, cd, ca), f1 = cosines(bc, cd, db);
  return {{t0[0], t0[1], t0[2], t1[0], t1[1], t1[2]}, {f0[0], f0[1], f0[2], f1[0], f1[1], f1[2]}};
}

// A flip must win by more than rounding, so no edge flips back and forth.
constexpr double kAngleMargin = 1e-12;

}  // namespace

std::string_view flipCriterionName(FlipCriterion c) {
  switch (c) {
    case FlipCriterion::Delaunay:
      return "delaunay";
    case FlipCriterion::MaxMinAngle:
      return "maxmin";
    case FlipCriterion::MinMaxAngle:
      return "minmax";
    case FlipCriterion::Valence:
      return "valence";
  }
  return "unknown";
}

std::optional<FlipCriterion> parseFlipCriterion(std::string_view name) {
  for (FlipCriterion c : {FlipCriterion::Delaunay, FlipCriterion::MaxMinAngle,
                          FlipCriterion::MinMaxAngle, FlipCriterion::Valence})
    if (flipCriterionName(c) == name) return c;
  return std::nullopt;
}

bool isLocallyDelaunay(const TriMesh& mesh, int t, int edge) {
  if (mesh.isConstrained(t, edge)) return true;
  const auto quad = edgeQuad(mesh, t, edge);
  if (!quad) return true;
  return incircle(mesh.point(quad->c), mesh.point(quad->a), mesh.point(quad->b),
                  mesh.point(quad->d)) <= 0;
}

EdgeFlipping::EdgeFlipping(TriMesh mesh, const FlipOptions& options)
    : mesh_(std::move(mesh)), options_(options) {
  if (!mesh_.hasAdjacency()) mesh_.buildAdjacency();
  const int n = mesh_.numTriangles();
  if (options_.focusBelow > 0) {
    const std::vector<char> poor = trianglesBelow(mesh_, options_.focusBelow);
    for (int t = n - 1; t >= 0; --t) {
      if (!poor[static_cast<size_t>(t)]) continue;
      for (int e = 2; e >= 0; --e) {
        const int across = mesh_.neighbours[static_cast<size_t>(t)][static_cast<size_t>(e)];
        if (across >= 0 && (across > t || !poor[static_cast<size_t>(across)]) &&
            !mesh_.isConstrained(t, e))
          pending_.push_back(3 * t + e);
      }
    }
  } else {
    pending_.reserve(static_cast<size_t>(3 * n / 2 + 16));
    for (int t = n - 1; t >= 0; --t)
      for (int e = 2; e >= 0; --e) {
        const int across = mesh_.neighbours[static_cast<size_t>(t)][static_cast<size_t>(e)];
        if (across > t && !mesh_.isConstrained(t, e)) pending_.push_back(3 * t + e);
      }
  }

  if (options_.criterion == FlipCriterion::Valence) {
    const size_t np = static_cast<size_t>(mesh_.numPoints());
    std::vector<int> triangles(np, 0), openEdges(np, 0);
    for (int t = 0; t < n; ++t) {
      const Triangle& tri = mesh_.triangle(t);
      for (int k = 0; k < 3; ++k) {
        ++triangles[static_cast<size_t>(tri[k])];
        if (mesh_.neighbours[static_cast<size_t>(t)][static_cast<size_t>(k)] < 0) {
          ++openEdges[static_cast<size_t>(tri[(k + 1) % 3])];
          ++openEdges[static_cast<size_t>(tri[(k + 2) % 3])];
        }
      }
    }
    // Interior angles, needed at boundary vertices only.
    std::vector<double> angle(np, 0.0);
    for (const Triangle& tri : mesh_.triangles)
      for (int k = 0; k < 3; ++k)
        if (openEdges[static_cast<size_t>(tri[k])] > 0)
          angle[static_cast<size_t>(tri[k])] += cornerAngle(
              mesh_.point(tri[k]), mesh_.point(tri[(k + 1) % 3]), mesh_.point(tri[(k + 2) % 3]));
    valence_.resize(np);
    std::vector<int> ideal(np);
    for (size_t v = 0; v < np; ++v) {
      valence_[v] = triangles[v] + openEdges[v] / 2;
      ideal[v] =
          openEdges[v] == 0
              ? 6
              : std::max(2, static_cast<int>(std::lround(angle[v] / (std::numbers::pi / 3))) + 1);
    }
    idealValence_ = std::make_shared<const std::vector<int>>(std::move(ideal));
  }
}

double EdgeFlipping::progress() const {
  return done() ? 1.0 : progress_;
}

void EdgeFlipping::updateProgress() {
  // Flips push edges back, so the tested share can shrink; progress bars only move forward.
  const double total = static_cast<double>(tested_) + static_cast<double>(pending_.size());
  if (total > 0) progress_ = std::max(progress_, static_cast<double>(tested_) / total);
}

void EdgeFlipping::push(int t, int edge) {
  if (mesh_.neighbours[static_cast<size_t>(t)][static_cast<size_t>(edge)] >= 0 &&
      !mesh_.isConstrained(t, edge))
    pending_.push_back(3 * t + edge);
}

bool EdgeFlipping::wantsFlip(const EdgeQuad& q) const {
  switch (options_.criterion) {
    case FlipCriterion::Delaunay:
      return incircle(mesh_.point(q.c), mesh_.point(q.a), mesh_.point(q.b), mesh_.point(q.d)) > 0 &&
             flipKeepsOrientation(mesh_, q);
    case FlipCriterion::MaxMinAngle: {
      // The smallest angle has the largest cosine.
      const QuadCosines k = quadCosines(mesh_, q);
      const double current = *std::max_element(k.current.begin(), k.current.end());
      const double flipped = *std::max_element(k.flipped.begin(), k.flipped.end());
      return flipped < current - kAngleMargin && flipKeepsOrientation(mesh_, q);
    }
    case FlipCriterion::MinMaxAngle: {
      const QuadCosines k = quadCosines(mesh_, q);
      const double current = *std::min_element(k.current.begin(), k.current.end());
      const double flipped = *std::min_element(k.flipped.begin(), k.flipped.end());
      return flipped > current + kAngleMargin && flipKeepsOrientation(mesh_, q);
    }
    case FlipCriterion::Valence: {
      auto deviation = [&](int v, int change) {
        const int d =
            valence_[static_cast<size_t>(v)] + change - (*idealValence_)[static_cast<size_t>(v)];
        return d * d;
      };
      const int current =
          deviation(q.a, 0) + deviation(q.b, 0) + deviation(q.c, 0) + deviation(q.d, 0);
      const int flipped =
          deviation(q.a, -1) + deviation(q.b, -1) + deviation(q.c, 1) + deviation(q.d, 1);
      if (flipped >= current || !flipKeepsOrientation(mesh_, q)) return false;
      const Vec2& a = mesh_.point(q.a);
      const Vec2& b = mesh_.point(q.b);
      const Vec2& c = mesh_.point(q.c);
      const Vec2& d = mesh_.point(q.d);
      const double worstNow = std::min(radiusRatio(c, a, b), radiusRatio(d, b, a));
      const double worstFlipped = std::min(radiusRatio(c, a, d), radiusRatio(d, b, c));
      return worstFlipped >= options_.valenceQualityFactor * worstNow;
    }
  }
  return false;
}

StepEvent EdgeFlipping::step() {
  while (!pending_.empty()) {
    const int code = pending_.back();
    pending_.pop_back();
    ++tested_;
    const int t = code / 3, e = code % 3;
    if (mesh_.isConstrained(t, e)) continue;
    const auto quad = edgeQuad(mesh_, t, e);
    if (!quad || !wantsFlip(*quad)) continue;
    const EdgeFlip flip = flipEdge(mesh_, *quad);
    ++counts_.flips;
    if (!valence_.empty()) {
      --valence_[static_cast<size_t>(quad->a)];
      --valence_[static_cast<size_t>(quad->b)];
      ++valence_[static_cast<size_t>(quad->c)];
      ++valence_[static_cast<size_t>(quad->d)];
    }
    // The quad's outer edges: a-d and c-a in the new t0, b-c and d-b in the new t1.
    push(quad->t0, 0);
    push(quad->t0, 2);
    push(quad->t1, 0);
    push(quad->t1, 2);
    updateProgress();
    return flip;
  }
  return std::monostate{};
}

}  // namespace fm
