#pragma once

// The stress suite's domain families, each drawn from a seed (the same domain on every platform):
// spiky stars with holes (randomDomain), random-walk polygons made simple, many small holes,
// near-degenerate boundaries (nearly collinear runs, vertices an ulp apart, spacing graded
// 1000:1 along one loop), and any of them moved to huge or tiny coordinates with an offset.
// A draw may still be refused by validate() (rounding at huge offsets); the caller counts those.
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "support/random_domains.h"

namespace fm::testing {

enum class DomainFamily {
  SpikyStar,     // a star with spikes, holes, slits, constraints (randomDomain)
  RandomWalk,    // a random walk closed and untangled into a simple polygon
  ManyHoles,     // a disc with dozens of small holes
  NearlyLinear,  // long runs of vertices within a few ulps of a straight line
  UlpApart,      // vertices one ulp apart along a boundary, and an ulp-deep notch
  Graded,        // one loop whose spacing shrinks 1000:1 along it
  Scaled,        // one of the others at 1e-6 or 1e6, offset far from the origin
};
constexpr int kDomainFamilies = 7;

inline const char* domainFamilyName(DomainFamily family) {
  static constexpr std::array<const char*, kDomainFamilies> names = {
      "spiky-star", "random-walk", "many-holes", "nearly-linear", "ulp-apart", "graded", "scaled"};
  return names[static_cast<size_t>(family)];
}

namespace detail {

inline double signedArea(const std::vector<Vec2>& loop) {
  double twice = 0.0;
  for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++)
    twice += loop[j].x() * loop[i].y() - loop[i].x() * loop[j].y();
  return 0.5 * twice;
}

inline void makeCounterClockwise(std::vector<Vec2>& loop) {
  if (signedArea(loop) < 0) std::reverse(loop.begin(), loop.end());
}

// The smallest distance between two edges of the closed loop that share no vertex.
inline double clearance(const std::vector<Vec2>& loop) {
  const size_t n = loop.size();
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      const Vec2 &a = loop[i], &b = loop[(i + 1) % n], &c = loop[j], &e = loop[(j + 1) % n];
      if (segmentsIntersect(a, b, c, e)) return 0.0;
      d = std::min({d, segmentDistance(a, c, e), segmentDistance(b, c, e), segmentDistance(c, a, b),
                    segmentDistance(e, a, b)});
    }
  return d;
}

// 2-opt: while two edges cross, reverse the path between them. The loop's length drops at each
// reversal, so it ends, with a simple polygon through the same points.
inline bool untangle(std::vector<Vec2>& loop) {
  const size_t n = loop.size();
  for (int round = 0; round < 10000; ++round) {
    bool crossed = false;
    for (size_t i = 0; i < n && !crossed; ++i)
      for (size_t j = i + 2; j < n && !crossed; ++j) {
        if (i == 0 && j == n - 1) continue;
        if (segmentsIntersect(loop[i], loop[i + 1], loop[j], loop[(j + 1) % n])) {
          std::reverse(loop.begin() + static_cast<std::ptrdiff_t>(i + 1),
                       loop.begin() + static_cast<std::ptrdiff_t>(j + 1));
          crossed = true;
        }
      }
    if (!crossed) return true;
  }
  return false;
}

inline std::vector<Vec2> circle(const Vec2& centre, double radius, int sides, bool clockwise) {
  std::vector<Vec2> loop;
  const double turn = (clockwise ? -2 : 2) * std::numbers::pi / sides;
  for (int i = 0; i < sides; ++i)
    loop.push_back(centre + radius * Vec2(std::cos(turn * i), std::sin(turn * i)));
  return loop;
}

inline int sidesFor(double radius, double h) {
  return std::max(5, static_cast<int>(std::ceil(2 * std::numbers::pi * radius / h)));
}

inline double spacingFor(double area, int triangles) {
  return std::sqrt(area / (0.433 * triangles));
}

inline RandomDomain randomWalk(SplitMix64& rng, int triangles) {
  for (;;) {
    const int steps = rng.integer(12, 40);
    std::vector<Vec2> corners;
    Vec2 p(0, 0);
    double heading = rng.uniform(0, 2 * std::numbers::pi);
    for (int i = 0; i < steps; ++i) {
      corners.push_back(p);
      heading += rng.uniform(-2.0, 2.0);
      p += rng.uniform(0.2, 1.0) * Vec2(std::cos(heading), std::sin(heading));
    }
    if (!untangle(corners)) continue;
    makeCounterClockwise(corners);
    const double area = signedArea(corners);
    if (!(area > 0.05)) continue;
    const double h = spacingFor(area, triangles);
    // Walls closer than half a spacing ask for triangles far below the size: that is the
    // near-degenerate families' job, not this one's.
    if (clearance(corners) < 0.5 * h) continue;
    RandomDomain result;
    result.spacing = h;
    result.domain.addLoop(discretise(corners, h, true), 1);
    result.description = std::to_string(steps) + " steps, h = " + std::to_string(h);
    return result;
  }
}

inline RandomDomain manyHoles(SplitMix64& rng, int triangles) {
  RandomDomain result;
  const double h = spacingFor(std::numbers::pi * 0.8, triangles);
  result.spacing = h;
  Domain& d = result.domain;
  d.addLoop(circle(Vec2(0, 0), 1.0, sidesFor(1.0, h), false), 1);
  std::vector<std::pair<Vec2, double>> holes;
  const int wanted = rng.integer(20, 60);
  for (int tries = 0; tries < 40 * wanted && static_cast<int>(holes.size()) < wanted; ++tries) {
    const double r = rng.uniform(0.6, 2.5) * h;
    const double rho = std::sqrt(rng.uniform()) * (1.0 - r - 1.5 * h);
    const double phi = rng.uniform(0, 2 * std::numbers::pi);
    const Vec2 c(rho * std::cos(phi), rho * std::sin(phi));
    bool clear = rho > 0;
    for (const auto& [other, rOther] : holes) clear = clear && (other - c).norm() > r + rOther + h;
    if (clear) holes.push_back({c, r});
  }
  for (const auto& [c, r] : holes) {
    d.addLoop(circle(c, r, std::max(3, sidesFor(r, h)), true), 2);
    d.holes.push_back(c);
  }
  result.description = std::to_string(holes.size()) + " holes, h = " + std::to_string(h);
  return result;
}

// A rectangle whose bottom side is split into many vertices that stray from the line by a few
// ulps (alternately up and down), and whose top has a nearly straight chain with a tiny bend.
inline RandomDomain nearlyLinear(SplitMix64& rng, int triangles) {
  RandomDomain result;
  const double width = rng.uniform(1.0, 3.0), height = rng.uniform(0.5, 1.0);
  const double h = spacingFor(width * height, triangles);
  result.spacing = h;
  std::vector<Vec2> loop;
  const int pieces = std::max(2, static_cast<int>(std::ceil(width / h)));
  for (int i = 0; i < pieces; ++i) {
    const double x = width * i / pieces;
    double y = 0.0;
    if (i > 0) {  // a few ulps of 1 off the line, either way
      const int ulps = rng.integer(-4, 4);
      y = ulps * std::numeric_limits<double>::epsilon();
    }
    loop.emplace_back(x, y);
  }
  const std::vector<Vec2> right = discretise({Vec2(width, 0), Vec2(width, height)}, h, false);
  loop.insert(loop.end(), right.begin(), right.end() - 1);
  // The top: a straight line whose points carry a relative error of 1e-15 .. 1e-12.
  const double bend = std::pow(10.0, rng.uniform(-15, -12));
  for (int i = pieces; i > 0; --i) {
    const double x = width * i / pieces;
    loop.emplace_back(x, height * (1 + bend * ((i % 2) ? 1 : -1)));
  }
  const std::vector<Vec2> left = discretise({Vec2(0, height), Vec2(0, 0)}, h, false);
  loop.insert(loop.end(), left.begin(), left.end() - 1);
  result.domain.addLoop(loop, 1);
  result.description = "bend " + std::to_string(bend) + ", h = " + std::to_string(h);
  return result;
}

// A polygon with a pair of vertices one ulp apart on one side (the shortest possible segment),
// and a vertex one ulp off the line through its neighbours on another.
inline RandomDomain ulpApart(SplitMix64& rng, int triangles) {
  RandomDomain result;
  const double side = rng.uniform(0.5, 2.0);
  const double h = spacingFor(side * side, triangles);
  result.spacing = h;
  std::vector<Vec2> bottom = discretise({Vec2(0, 0), Vec2(side, 0)}, h, false);
  std::vector<Vec2> loop(bottom.begin(), bottom.end() - 1);
  // One bottom vertex gets a twin one ulp to its right.
  const size_t at = static_cast<size_t>(rng.integer(1, static_cast<int>(loop.size()) - 1));
  const Vec2 twin(std::nextafter(loop[at].x(), 2 * side), 0.0);
  loop.insert(loop.begin() + static_cast<std::ptrdiff_t>(at + 1), twin);
  const std::vector<Vec2> right = discretise({Vec2(side, 0), Vec2(side, side)}, h, false);
  for (size_t i = 0; i + 1 < right.size(); ++i) {
    Vec2 p = right[i];
    if (i == right.size() / 2) p.x() = std::nextafter(p.x(), 0.0);  // one ulp inwards
    loop.push_back(p);
  }
  const std::vector<Vec2> rest =
      discretise({Vec2(side, side), Vec2(0, side), Vec2(0, 0)}, h, false);
  loop.insert(loop.end(), rest.begin(), rest.end() - 1);
  result.domain.addLoop(loop, 1);
  result.description = "twin at bottom vertex " + std::to_string(at) + ", h = " + std::to_string(h);
  return result;
}

// A wedge narrowing to the right whose boundary spacing shrinks geometrically 1000:1 along its
// bottom and top: the size field must grade from h to h / 1000 within one loop.
inline RandomDomain graded(SplitMix64& rng, int triangles) {
  RandomDomain result;
  const double width = rng.uniform(1.0, 2.0), height = rng.uniform(0.3, 0.8);
  // A quarter of the count at the coarse end: the graded end adds about as many again as the
  // other families make in all.
  const double h = spacingFor(0.5 * width * height, std::max(1, triangles / 4));
  const double ratio = 1000.0;
  // n spacings h * q^k, q^(n-1) = 1 / ratio, the fewest whose sum reaches the width, then all
  // scaled to end exactly there (the ratio stays).
  std::vector<double> steps;
  for (int n = 2;; ++n) {
    const double q = std::pow(ratio, -1.0 / (n - 1));
    double sum = 0.0;
    steps.clear();
    for (int k = 0; k < n; ++k) {
      steps.push_back(h * std::pow(q, k));
      sum += steps.back();
    }
    if (sum >= width || n > 5000) {
      for (double& step : steps) step *= width / sum;
      break;
    }
  }
  std::vector<double> xs{0.0};
  for (size_t k = 0; k + 1 < steps.size(); ++k) xs.push_back(xs.back() + steps[k]);
  const double end = steps.back();
  const double tip = rng.integer(4, 12) * end;  // the right side: a few of the finest spacings
  auto topY = [&](double x) { return height + (tip - height) * x / width; };
  std::vector<Vec2> loop;
  for (double x : xs) loop.emplace_back(x, 0.0);
  const std::vector<Vec2> right = discretise({Vec2(width, 0), Vec2(width, tip)}, end, false);
  loop.insert(loop.end(), right.begin(), right.end() - 1);
  loop.emplace_back(width, tip);
  for (size_t i = xs.size(); i-- > 1;) loop.emplace_back(xs[i], topY(xs[i]));
  const std::vector<Vec2> left = discretise({Vec2(0, height), Vec2(0, 0)}, steps.front(), false);
  loop.insert(loop.end(), left.begin(), left.end() - 1);
  result.spacing = h;
  result.domain.addLoop(loop, 1);
  result.description = std::to_string(xs.size()) + " graded stations, h = " + std::to_string(h);
  return result;
}

}  // namespace detail

// The domain of `family` for `seed`, about `triangles` triangles at its boundary's spacing.
inline RandomDomain familyDomain(DomainFamily family, std::uint64_t seed, int triangles = 600) {
  SplitMix64 rng(seed * 0x9e3779b97f4a7c15ull + static_cast<std::uint64_t>(family));
  RandomDomain result;
  switch (family) {
    case DomainFamily::SpikyStar: {
      RandomDomainFeatures features;
      features.triangles = triangles;
      features.holes = rng.integer(0, 4);
      features.slits = rng.integer(0, 1);
      features.constraints = rng.integer(0, 1);
      features.isolated = rng.integer(0, 2);
      result = randomDomain(seed, features);
      break;
    }
    case DomainFamily::RandomWalk:
      result = detail::randomWalk(rng, triangles);
      break;
    case DomainFamily::ManyHoles:
      result = detail::manyHoles(rng, triangles);
      break;
    case DomainFamily::NearlyLinear:
      result = detail::nearlyLinear(rng, triangles);
      break;
    case DomainFamily::UlpApart:
      result = detail::ulpApart(rng, triangles);
      break;
    case DomainFamily::Graded:
      result = detail::graded(rng, triangles);
      break;
    case DomainFamily::Scaled: {
      // Not UlpApart: moved and rounded, its ulp-apart twins would merge.
      constexpr DomainFamily bases[] = {DomainFamily::SpikyStar, DomainFamily::RandomWalk,
                                        DomainFamily::ManyHoles, DomainFamily::NearlyLinear,
                                        DomainFamily::Graded};
      const DomainFamily base = bases[rng.integer(0, 4)];
      result = familyDomain(base, seed, triangles);
      const double scale = rng.chance(0.5) ? 1e-6 : 1e6;
      // An offset of a thousand domain sizes: the coordinates keep about 12 of their 16 digits.
      const Vec2 offset = scale * 1e3 * Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1));
      for (DomainVertex& v : result.domain.vertices) v.position = v.position * scale + offset;
      for (Vec2& p : result.domain.holes) p = p * scale + offset;
      result.spacing *= scale;
      result.description = std::string(domainFamilyName(base)) + " at scale " +
                           std::to_string(scale) + ": " + result.description;
      break;
    }
  }
  result.description = std::string(domainFamilyName(family)) + " seed " + std::to_string(seed) +
                       ": " + result.description;
  return result;
}

}  // namespace fm::testing
