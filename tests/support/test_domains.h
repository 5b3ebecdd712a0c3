#pragma once

// Domains shared by the tests and the benchmarks. Header-only.
#include <cmath>
#include <numbers>
#include <vector>

#include "core/domain/domain.h"

namespace fm::test {

// The unit square's boundary, counter-clockwise from (0, 0), with n points on each side.
inline std::vector<Vec2> unitSquareLoop(int n) {
  std::vector<Vec2> loop;
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < n; ++i) {
      const double t = double(i) / n;
      loop.push_back(side == 0   ? Vec2(t, 0)
                     : side == 1 ? Vec2(1, t)
                     : side == 2 ? Vec2(1 - t, 1)
                                 : Vec2(0, 1 - t));
    }
  return loop;
}

// The unit square minus a circle of radius r about (0.5, 0.5), both loops pre-discretised at h
// (outer marker 1, CCW; the circle marker 2, CW, with a hole point at its centre): the domain of
// the advancing-front benchmark.
inline Domain squareMinusCircle(double h, double r = 0.25) {
  Domain d;
  d.addLoop(unitSquareLoop(static_cast<int>(std::lround(1.0 / h))), 1);
  const int m = static_cast<int>(std::lround(2 * std::numbers::pi * r / h));
  std::vector<Vec2> hole;
  for (int i = 0; i < m; ++i) {
    const double t = -2 * std::numbers::pi * i / m;
    hole.push_back(Vec2(0.5 + r * std::cos(t), 0.5 + r * std::sin(t)));
  }
  d.addLoop(hole, 2);
  d.holes.push_back(Vec2(0.5, 0.5));
  return d;
}

}  // namespace fm::test
