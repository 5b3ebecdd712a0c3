#pragma once

#include <optional>
#include <string>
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

// The advancing front's knobs (seed 000 slides 9-10, seed 002 fig. 5). Lengths are in units of
// the step's local size s: the target size at Opt, clamped against the base edge's length.
struct FrontOptions {
  // The apex's sides are s = clamp(target size, minApexRatio |AB|, maxApexRatio |AB|), so the
  // front grades towards the target size without making slivers.
  double minApexRatio = 0.6;
  double maxApexRatio = 1.3;
  // The first candidate ball around Opt has radius ballRadius * s; it doubles when nothing in it
  // is valid, at most maxBallDoublings times, then the constrained-Delaunay fallback decides.
  double ballRadius = 0.8;
  int maxBallDoublings = 5;
  // A new point closer than nodeProximity * s to a front node, or edgeProximity * s to a front
  // edge, is rejected (both must stay below ballRadius).
  double nodeProximity = 0.5;
  double edgeProximity = 0.35;
  // An existing node's score is its triangle's radius ratio times this: the preference that closes
  // fronts instead of leaving slivers for later.
  double existingNodeBonus = 1.25;
};

// Empty when the options make sense; otherwise what is wrong with them, naming the field.
std::string frontOptionsProblem(const FrontOptions& options);

// Divide and conquer's knobs (seed 000 slides 21-35).
struct PartitionOptions {
  // A box is cut again while it should hold more than this many triangles (its area inside the
  // domain over sqrt(3)/4 h^2). Bigger leaves: fewer merge zones and less parallelism.
  double leafTriangles = 20000;
  // The empty zone beside each cut, in local sizes: leaves stop this far from the cut, and the
  // merge meshes the strip between them. Wider: better merge-zone triangles, more merge work.
  double emptyZone = 1.0;
};

// Empty when the options make sense; otherwise what is wrong with them, naming the field.
std::string partitionOptionsProblem(const PartitionOptions& options);

struct MeshOptions {
  Algorithm algorithm = Algorithm::AdvancingFront;
  SizeOptions size;
  FrontOptions front;
  PartitionOptions partition;
  bool cleanup = true;  // the light smoothing-and-flips pass after meshing
  int threads = 0;      // 0: all hardware threads (divide and conquer)
};

}  // namespace fm
