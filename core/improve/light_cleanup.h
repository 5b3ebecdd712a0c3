#pragma once

#include "core/improve/improvement.h"

namespace fm {

// The radius ratio below which the light cleanup works on a triangle's neighbourhood.
inline constexpr double kLightCleanupFocus = 0.9;

// The light cleanup a mesher runs on its raw output: quality flips, a few smart-Laplacian
// sweeps, quality flips again. Boundary vertices stay fixed unless told to slide. The flips
// work from the triangles below flipFocusBelow (FlipOptions::focusBelow): on every sample and
// at 1M triangles they make the same flips as a whole-mesh pass. The sweeps cover the whole
// mesh by default: focused on the poor triangles (smoothFocusBelow, SmoothingOptions) they cost
// a tenth, but every sample's mean radius ratio drops (by 0.0009 to 0.008 at a focus of 0.9).
struct LightCleanupOptions {
  int sweeps = 3;
  double flipFocusBelow = kLightCleanupFocus;  // 0: every edge
  double smoothFocusBelow = 0.0;               // 0: every movable vertex
  bool flips = true;
  FlipCriterion flipCriterion = FlipCriterion::MaxMinAngle;
  BoundaryMode boundary = BoundaryMode::Fixed;
  std::vector<int> pinned;  // vertices that stay fixed besides the boundary's (SmoothingOptions)
  double reportThreshold = kPoorRadiusRatio;
};

// The stages of the light cleanup, for an Improvement the editor can step through.
ImproveOptions lightCleanupPlan(const LightCleanupOptions& options = {});

ImproveReport lightCleanup(TriMesh& mesh, const LightCleanupOptions& options = {},
                           const CancelToken& cancel = {}, const ProgressSink& progress = {});

}  // namespace fm
