#pragma once

#include <vector>

#include "core/geometry/bbox.h"
#include "core/geometry/vec2.h"

namespace fm {

// A point where the element size is `size`, blending into the surrounding field over `radius`.
struct PointSource {
  Vec2 position{0, 0};
  double size = 0.0;
  double radius = 0.0;
};

struct SizeOptions {
  // Automatic: sizes come from the boundary's own spacing (and per-vertex sizes where set),
  // spread inside by a smoothed field. Otherwise the uniform size h applies.
  bool automatic = true;
  // With automatic, for the front meshers (af, dc): the hybrid's converged element-size function
  // (seed 002: a Laplace field on its own mesh of the domain) instead of the background quadtree's.
  bool hybrid = false;
  double h = 0.0;
  std::vector<PointSource> sources;
};

// The uniform size the editor offers before the user picks one: a fortieth of the diagonal of
// the domain's bounds (0.05 for empty bounds).
inline double suggestedUniformSize(const BBox& bounds) {
  const double diagonal = bounds.diagonal();
  return diagonal > 0 ? diagonal / 40.0 : 0.05;
}

}  // namespace fm
