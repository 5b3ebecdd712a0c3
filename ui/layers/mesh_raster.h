#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry/vec2.h"

namespace fm::ui {

// Square pixels over the world: pixel (i, j) covers origin + [i, i + 1) x [j, j + 1) pixels of
// side `size`, row 0 at the bottom. Pixel p = j * width + i.
struct PixelGrid {
  Vec2 origin;  // the lower left corner of pixel (0, 0)
  double size = 1.0;
  int width = 0;
  int height = 0;

  int count() const { return width * height; }
};

// Which triangle each pixel of the grid shows, of those given by their `corners` (three point
// indices each) into `xyz` (x, y, z per point; z is ignored), filled as a GPU draws them (a pixel
// shows a triangle that covers its centre), except that a triangle covering no pixel centre
// (smaller than a pixel) still shows at its centroid's pixel: none vanishes. Where several
// triangles fall in one pixel, the lowest rank wins, then the lowest index; `ranks` is empty (all
// equal) or holds one per triangle. A pixel no triangle falls in holds -1. Runs on all cores.
std::vector<int> rasteriseTriangles(std::span<const double> xyz, std::span<const int> corners,
                                    const PixelGrid& grid, const std::vector<std::uint32_t>& ranks);

// The rank of a quality value for rasteriseTriangles, so that the worst triangle wins its pixel:
// lower ranks for lower values when higher is better, for higher values otherwise; NaN (a
// degenerate triangle) is the worst of all.
std::uint32_t worstFirstRank(float quality, bool higherIsBetter);

}  // namespace fm::ui
