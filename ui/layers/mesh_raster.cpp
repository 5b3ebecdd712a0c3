#include "ui/layers/mesh_raster.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <utility>

namespace fm::ui {

namespace {

constexpr std::uint64_t kNoTriangle = std::numeric_limits<std::uint64_t>::max();

// The first and last pixel index whose centre lies in [low, high] (first > last: none), within
// [0, count).
std::pair<int, int> centresWithin(double low, double high, int count) {
  const double first = std::max(0.0, std::ceil(low - 0.5));
  const double last = std::min(count - 1.0, std::floor(high - 0.5));
  if (!(first <= last)) return {1, 0};
  return {static_cast<int>(first), static_cast<int>(last)};
}

// Twice the signed area of (a, b, p): >= 0 when p is left of or on a→b.
double edgeFunction(const Vec2& a, const Vec2& b, double px, double py) {
  return (b.x() - a.x()) * (py - a.y()) - (b.y() - a.y()) * (px - a.x());
}

// Keeps the lower key in a pixel, from any thread.
void markPixel(std::uint64_t& pixel, std::uint64_t key) {
  std::atomic_ref<std::uint64_t> slot(pixel);
  std::uint64_t current = slot.load(std::memory_order_relaxed);
  while (key < current && !slot.compare_exchange_weak(current, key, std::memory_order_relaxed)) {
  }
}

}  // namespace

std::uint32_t worstFirstRank(float quality, bool higherIsBetter) {
  if (std::isnan(quality)) return 0;
  // The float's bits, reordered so that unsigned order is numeric order.
  const auto bits = std::bit_cast<std::uint32_t>(quality);
  const std::uint32_t ordered = (bits & 0x80000000u) ? ~bits : bits | 0x80000000u;
  // Both orders keep 0 for NaN: no finite or infinite float maps to 0 or ~0.
  return higherIsBetter ? ordered : ~ordered;
}

std::vector<int> rasteriseTriangles(std::span<const double> xyz, std::span<const int> corners,
                                    const PixelGrid& grid,
                                    const std::vector<std::uint32_t>& ranks) {
  const int triangles = static_cast<int>(corners.size() / 3);
  const int pixels = std::max(0, grid.count());
  std::vector<std::uint64_t> keys(static_cast<size_t>(pixels), kNoTriangle);
  std::vector<int> shown(static_cast<size_t>(pixels), -1);
  if (pixels == 0 || triangles <= 0 || !(grid.size > 0)) return shown;

  // The points in pixel units, once (each is a corner of about six triangles).
  const int np = static_cast<int>(xyz.size() / 3);
  std::vector<Vec2> at(static_cast<size_t>(np));
  const double scale = 1.0 / grid.size;
  tbb::parallel_for(tbb::blocked_range<int>(0, np, 16384), [&](const tbb::blocked_range<int>& r) {
    for (int v = r.begin(); v < r.end(); ++v)
      at[static_cast<size_t>(v)] =
          (Vec2(xyz[3 * static_cast<size_t>(v)], xyz[3 * static_cast<size_t>(v) + 1]) -
           grid.origin) *
          scale;
  });

  const int width = grid.width, height = grid.height;
  tbb::parallel_for(
      tbb::blocked_range<int>(0, triangles, 8192), [&](const tbb::blocked_range<int>& r) {
        for (int t = r.begin(); t < r.end(); ++t) {
          const int* tri = corners.data() + 3 * static_cast<size_t>(t);
          Vec2 a = at[static_cast<size_t>(tri[0])];
          Vec2 b = at[static_cast<size_t>(tri[1])];
          Vec2 c = at[static_cast<size_t>(tri[2])];
          const double left = std::min({a.x(), b.x(), c.x()});
          const double right = std::max({a.x(), b.x(), c.x()});
          const double bottom = std::min({a.y(), b.y(), c.y()});
          const double top = std::max({a.y(), b.y(), c.y()});
          if (!(right >= 0 && left <= width && top >= 0 && bottom <= height)) continue;
          const std::uint64_t rank = ranks.empty() ? 0 : ranks[static_cast<size_t>(t)];
          const std::uint64_t key = rank << 32 | static_cast<std::uint32_t>(t);
          double area = edgeFunction(a, b, c.x(), c.y());
          if (area < 0) {
            std::swap(b, c);
            area = -area;
          }
          bool covers = false;
          if (area > 0) {
            const auto [i0, i1] = centresWithin(left, right, width);
            const auto [j0, j1] = centresWithin(bottom, top, height);
            for (int j = j0; j <= j1; ++j) {
              const double y = j + 0.5;
              for (int i = i0; i <= i1; ++i) {
                const double x = i + 0.5;
                if (edgeFunction(a, b, x, y) >= 0 && edgeFunction(b, c, x, y) >= 0 &&
                    edgeFunction(c, a, x, y) >= 0) {
                  markPixel(keys[static_cast<size_t>(j) * width + i], key);
                  covers = true;
                }
              }
            }
          }
          if (covers) continue;
          const Vec2 centroid = (a + b + c) / 3.0;
          const double i = std::floor(centroid.x()), j = std::floor(centroid.y());
          if (i >= 0 && i < width && j >= 0 && j < height)
            markPixel(keys[static_cast<size_t>(j) * width + static_cast<size_t>(i)], key);
        }
      });

  tbb::parallel_for(tbb::blocked_range<int>(0, pixels, 65536),
                    [&](const tbb::blocked_range<int>& r) {
                      for (int p = r.begin(); p < r.end(); ++p) {
                        const std::uint64_t key = keys[static_cast<size_t>(p)];
                        if (key != kNoTriangle)
                          shown[static_cast<size_t>(p)] = static_cast<int>(key & 0xffffffffu);
                      }
                    });
  return shown;
}

}  // namespace fm::ui
