#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "core/geometry/vec2.h"

// The one home of the meshing options and their defaults: the CLI, the GUI and the project
// file all read and write this struct.
namespace fm {

enum class Algorithm { AdvancingFront, DivideAndConquer };

std::string_view algorithmName(Algorithm a);  // "af", "dc"
std::optional<Algorithm> parseAlgorithm(std::string_view name);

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
  double h = 0.0;
  std::vector<PointSource> sources;
};

struct MeshOptions {
  Algorithm algorithm = Algorithm::AdvancingFront;
  SizeOptions size;
  bool cleanup = true;  // the light smoothing-and-flips pass after meshing
  int threads = 0;      // 0: all hardware threads
};

}  // namespace fm
