#include "core/delaunay/insertion_order.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "core/geometry/bbox.h"

namespace fm {

namespace {

std::uint64_t splitMix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::uint32_t cell(double value, double lo, double hi) {
  if (!(hi > lo)) return 0;
  const double t = (value - lo) / (hi - lo);
  if (!(t > 0)) return 0;
  if (t >= 1) return 0xffffffffu;
  return static_cast<std::uint32_t>(t * 4294967295.0);
}

}  // namespace

std::uint64_t hilbertIndex(const Vec2& p, const Vec2& lo, const Vec2& hi) {
  std::uint32_t x = cell(p.x(), lo.x(), hi.x());
  std::uint32_t y = cell(p.y(), lo.y(), hi.y());
  std::uint64_t d = 0;
  for (std::uint32_t s = 1u << 31; s > 0; s >>= 1) {
    const std::uint32_t rx = (x & s) ? 1 : 0;
    const std::uint32_t ry = (y & s) ? 1 : 0;
    d += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {  // rotate the quadrant
      if (rx == 1) {
        x = ~x;
        y = ~y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

std::vector<int> brioOrder(const std::vector<Vec2>& points, std::uint64_t seed) {
  BBox box;
  for (const Vec2& p : points)
    if (std::isfinite(p.x()) && std::isfinite(p.y())) box.extend(p);
  struct Key {
    int round;
    std::uint64_t hilbert;
    int index;
  };
  std::vector<Key> keys(points.size());
  constexpr int kRounds = 24;
  std::uint64_t state = seed;
  for (size_t i = 0; i < points.size(); ++i) {
    // Half the points go to the last round, a quarter to the one before, and so on.
    const int level = std::countr_zero(splitMix(state) | (1ull << kRounds));
    keys[i] = {kRounds - level, box.empty() ? 0 : hilbertIndex(points[i], box.min, box.max),
               static_cast<int>(i)};
  }
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    if (a.round != b.round) return a.round < b.round;
    if (a.hilbert != b.hilbert) return a.hilbert < b.hilbert;
    return a.index < b.index;
  });
  std::vector<int> order(points.size());
  for (size_t i = 0; i < keys.size(); ++i) order[i] = keys[i].index;
  return order;
}

}  // namespace fm
