#pragma once

#include <string>

namespace fm {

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

}  // namespace fm
