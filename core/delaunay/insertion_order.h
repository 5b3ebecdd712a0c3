#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry/vec2.h"

namespace fm {

// A biased randomised insertion order (BRIO, Amenta-Choi-Rote): the points fall into rounds of
// doubling size at random, and each round is sorted along a Hilbert curve, so that a walk from
// the last triangle finds the next point in a few steps while the expected work stays that of a
// random order. The same points and seed give the same order. Returns indices into points.
std::vector<int> brioOrder(const std::vector<Vec2>& points, std::uint64_t seed = 1);

// The point's index along a Hilbert curve of 2^32 x 2^32 cells over [lo, hi].
std::uint64_t hilbertIndex(const Vec2& p, const Vec2& lo, const Vec2& hi);

}  // namespace fm
