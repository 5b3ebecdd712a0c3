#pragma once

// Seeded random domains for robustness tests: star polygons with sharp spikes, holes, interior
// constraint chains, narrow slits and isolated vertices, every boundary pre-discretised at a
// spacing h. The same seed gives the same domain on every platform (own integer-based
// generator, no <random> distributions).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/domain/domain.h"

namespace fm::testing {

struct RandomDomainFeatures {
  bool spikes = true;
  int holes = 0;
  int constraints = 0;  // interior constraint chains
  int slits = 0;        // narrow notches cut into the outer boundary
  int isolated = 0;     // vertices inside the region, on no segment
  int triangles = 800;  // roughly how many triangles the spacing should give
};

struct RandomDomain {
  Domain domain;
  double spacing = 0.0;  // the boundary's discretisation step h
  std::string description;
};

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) {  // [lo, hi]
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(double p) { return uniform() < p; }

 private:
  std::uint64_t state_;
};

namespace detail {

inline double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

// True if the closed segments ab and cd share a point.
inline bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto orient = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    const double v = (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
    return (v > 0) - (v < 0);
  };
  auto onSegment = [](const Vec2& p, const Vec2& q, const Vec2& r) {  // r on pq, given collinear
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 != o2 && o3 != o4 && o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0) return true;
  return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d)) ||
         (o3 == 0 && onSegment(c, d, a)) || (o4 == 0 && onSegment(c, d, b));
}

// Splits the closed polyline into pieces no longer than h.
inline std::vector<Vec2> discretise(const std::vector<Vec2>& corners, double h, bool closed) {
  std::vector<Vec2> out;
  const size_t n = corners.size();
  const size_t edges = closed ? n : n - 1;
  for (size_t i = 0; i < edges; ++i) {
    const Vec2& a = corners[i];
    const Vec2& b = corners[(i + 1) % n];
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / h - 1e-9)));
    for (int k = 0; k < pieces; ++k) out.push_back(a + (b - a) * (double(k) / pieces));
  }
  if (!closed) out.push_back(corners.back());
  return out;
}

inline bool simple(const std::vector<Vec2>& loop) {
  const size_t n = loop.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (segmentsIntersect(loop[i], loop[(i + 1) % n], loop[j], loop[(j + 1) % n])) return false;
    }
  return true;
}

inline double loopDistance(const Vec2& p, const std::vector<Vec2>& loop) {
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < loop.size(); ++i)
    d = std::min(d, segmentDistance(p, loop[i], loop[(i + 1) % loop.size()]));
  return d;
}

inline bool insideLoop(const Vec2& p, const std::vector<Vec2>& loop) {
  bool inside = false;
  for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const Vec2 &a = loop[i], &b = loop[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

}  // namespace detail

// One random domain. The outer loop is a star polygon (optionally with spikes of 2-20 degree
// tips and slits 0.2-2 spacings wide), the holes are small polygons, the constraint chains
// straight lines through the interior. Invalid draws are redrawn, so the result is a valid
// planar straight-line graph.
inline RandomDomain randomDomain(std::uint64_t seed, const RandomDomainFeatures& features) {
  using std::numbers::pi;
  for (std::uint64_t attempt = 0; attempt < 10000; ++attempt) {
    SplitMix64 rng(seed * 0x100000001b3ull + attempt);
    RandomDomain result;
    // Star control points: angles with gaps, radii in [0.6, 1].
    const int count = rng.integer(7, 18);
    std::vector<double> angles;
    for (int i = 0; i < count; ++i) angles.push_back(2 * pi * (i + rng.uniform(0.1, 0.9)) / count);
    struct Corner {
      double angle, radius;
    };
    std::vector<Corner> star;
    int spikes = 0;
    for (double a : angles) {
      if (features.spikes && rng.chance(0.3)) {
        // A spike: the tip far out, its two feet close in angle around it.
        const double tipAngle = rng.uniform(2.0, 20.0) * pi / 180;
        const double length = rng.uniform(0.6, 1.4);
        const double foot = rng.uniform(0.55, 0.75);
        const double halfWidth = std::tan(0.5 * tipAngle) * length;
        const double delta = std::atan2(halfWidth, foot);
        star.push_back({a - delta, foot});
        star.push_back({a, foot + length});
        star.push_back({a + delta, foot});
        ++spikes;
      } else {
        star.push_back({a, rng.uniform(0.6, 1.0)});
      }
    }
    double minRadius = 1.0;
    for (const Corner& c : star) minRadius = std::min(minRadius, c.radius);
    const double area = pi * 0.64;
    const double h = std::sqrt(area / (0.433 * features.triangles));
    result.spacing = h;

    // Slits: a funnel from two consecutive corners to a mouth, then parallel walls inward.
    std::vector<int> slitAfter;
    for (int s = 0; s < features.slits; ++s)
      slitAfter.push_back(rng.integer(0, static_cast<int>(star.size()) - 1));
    std::vector<std::vector<Vec2>> slitWalls(star.size());
    for (int s = 0; s < features.slits; ++s) {
      const size_t i = static_cast<size_t>(slitAfter[static_cast<size_t>(s)]);
      const Corner& c0 = star[i];
      const Corner& c1 = star[(i + 1) % star.size()];
      double a1 = c1.angle;
      if (a1 < c0.angle) a1 += 2 * pi;
      const double theta = 0.5 * (c0.angle + a1);
      const double width = rng.uniform(0.2, 2.0) * h;
      const Vec2 u(std::cos(theta), std::sin(theta)), n(-u.y(), u.x());
      const double mouth = 0.5 * std::min(c0.radius, c1.radius);
      const double depth = rng.uniform(0.3, 0.8) * mouth;
      std::vector<Vec2>& wall = slitWalls[i];
      wall.push_back(mouth * u - 0.5 * width * n);
      wall.push_back((mouth - depth) * u - 0.5 * width * n);
      wall.push_back((mouth - depth) * u + 0.5 * width * n);
      wall.push_back(mouth * u + 0.5 * width * n);
    }
    std::vector<Vec2> outer;
    for (size_t i = 0; i < star.size(); ++i) {
      const Corner& c = star[i];
      const Corner& next = star[(i + 1) % star.size()];
      const Vec2 nextPoint(next.radius * std::cos(next.angle), next.radius * std::sin(next.angle));
      std::vector<Vec2> chain = {Vec2(c.radius * std::cos(c.angle), c.radius * std::sin(c.angle))};
      for (const Vec2& w : slitWalls[i]) chain.push_back(w);
      chain.push_back(nextPoint);
      std::vector<Vec2> pieces = detail::discretise(chain, h, false);
      pieces.pop_back();  // the next corner starts the next chain (a slit's cap: 1 or 2 edges)
      outer.insert(outer.end(), pieces.begin(), pieces.end());
    }
    if (!detail::simple(outer)) continue;

    Domain& d = result.domain;
    d.addLoop(outer, 1);
    const double inner = std::min(minRadius, 0.5) * 0.8;  // the holes and chains stay in here

    // Holes and chains that find no room after 50 tries are left out (the description counts
    // what was placed).
    std::vector<std::pair<Vec2, double>> holes;
    for (int k = 0; k < features.holes; ++k) {
      bool placed = false;
      for (int tries = 0; tries < 50 && !placed; ++tries) {
        const double r = rng.uniform(std::max(1.5 * h, 0.04), 0.2);
        const double rho = rng.uniform(0.0, 1.0) * inner, phi = rng.uniform(0.0, 2 * pi);
        const Vec2 c(rho * std::cos(phi), rho * std::sin(phi));
        if (detail::loopDistance(c, outer) < r + 1.5 * h) continue;
        bool clear = true;
        for (const auto& [other, rOther] : holes)
          clear = clear && (other - c).norm() > r + rOther + 1.5 * h;
        if (!clear) continue;
        holes.push_back({c, r});
        placed = true;
      }
    }
    for (const auto& [c, r] : holes) {
      const int sides = std::max(5, static_cast<int>(std::ceil(2 * pi * r / h)));
      std::vector<Vec2> loop;
      for (int i = 0; i < sides; ++i)
        loop.push_back(c + r * Vec2(std::cos(-2 * pi * i / sides), std::sin(-2 * pi * i / sides)));
      d.addLoop(loop, 2);
      d.holes.push_back(c);
    }

    int chains = 0;
    for (int k = 0; k < features.constraints; ++k) {
      bool placed = false;
      for (int tries = 0; tries < 50 && !placed; ++tries) {
        const double rho = rng.uniform(0.0, 1.0) * inner, phi = rng.uniform(0.0, 2 * pi);
        const Vec2 a(rho * std::cos(phi), rho * std::sin(phi));
        const double len = rng.uniform(2 * h, 0.6), dir = rng.uniform(0.0, 2 * pi);
        const Vec2 b = a + len * Vec2(std::cos(dir), std::sin(dir));
        bool clear = detail::loopDistance(a, outer) > 1.5 * h &&
                     detail::loopDistance(b, outer) > 1.5 * h && detail::insideLoop(b, outer);
        for (size_t i = 0; clear && i < outer.size(); ++i)
          clear = !detail::segmentsIntersect(a, b, outer[i], outer[(i + 1) % outer.size()]);
        for (const auto& [c, r] : holes)
          clear = clear && detail::segmentDistance(c, a, b) > r + 1.5 * h;
        for (size_t s = 0; clear && s < d.segments.size(); ++s) {
          const Segment& seg = d.segments[s];
          if (seg.marker != 3) continue;
          const Vec2 &p = d.point(seg.a), &q = d.point(seg.b);
          clear = !detail::segmentsIntersect(a, b, p, q) && detail::segmentDistance(p, a, b) > h &&
                  detail::segmentDistance(a, p, q) > h && detail::segmentDistance(b, p, q) > h;
        }
        if (!clear) continue;
        const std::vector<Vec2> chain = detail::discretise({a, b}, h, false);
        int previous = d.addVertex(chain[0]);
        for (size_t i = 1; i < chain.size(); ++i) {
          const int v = d.addVertex(chain[i]);
          d.addSegment(previous, v, 3);
          previous = v;
        }
        placed = true;
        ++chains;
      }
    }

    for (int k = 0; k < features.isolated; ++k) {
      for (int tries = 0; tries < 50; ++tries) {
        const double rho = rng.uniform(0.0, 1.0) * inner, phi = rng.uniform(0.0, 2 * pi);
        const Vec2 p(rho * std::cos(phi), rho * std::sin(phi));
        bool clear = detail::loopDistance(p, outer) > h;
        for (const auto& [c, r] : holes) clear = clear && (p - c).norm() > r + h;
        for (const Segment& seg : d.segments)
          clear = clear && detail::segmentDistance(p, d.point(seg.a), d.point(seg.b)) > 0.5 * h;
        for (const DomainVertex& v : d.vertices) clear = clear && (v.position - p).norm() > 0.5 * h;
        if (!clear) continue;
        d.addVertex(p);
        break;
      }
    }
    result.description = "seed " + std::to_string(seed) + ": " + std::to_string(spikes) +
                         " spikes, " + std::to_string(holes.size()) + " holes, " +
                         std::to_string(chains) + " constraints, " +
                         std::to_string(features.slits) + " slits, h = " + std::to_string(h);
    return result;
  }
  throw std::runtime_error("randomDomain: no valid domain drawn for seed " + std::to_string(seed));
}

// The standard robustness set: count domains cycling through spiky stars, stars with holes,
// with interior constraints, with slits, and all of them together.
inline std::vector<RandomDomain> randomDomainSet(int count, std::uint64_t seed = 1,
                                                 int triangles = 800) {
  std::vector<RandomDomain> out;
  for (int i = 0; i < count; ++i) {
    RandomDomainFeatures f;
    f.triangles = triangles;
    switch (i % 5) {
      case 0:
        break;
      case 1:
        f.holes = 1 + i % 3;
        break;
      case 2:
        f.constraints = 1 + i % 3;
        f.isolated = i % 4;
        break;
      case 3:
        f.slits = 1 + i % 2;
        break;
      default:
        f.holes = 1 + i % 2;
        f.constraints = 1 + i % 2;
        f.slits = 1;
        f.isolated = 2;
        break;
    }
    out.push_back(randomDomain(seed + static_cast<std::uint64_t>(i), f));
  }
  return out;
}

}  // namespace fm::testing
