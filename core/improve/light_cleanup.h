#pragma once

#include "core/improve/improvement.h"

namespace fm {

// The light cleanup a mesher runs on its raw output: quality flips, a few smart-Laplacian
// sweeps, quality flips again. Boundary vertices stay fixed unless told to slide.
struct LightCleanupOptions {
  int sweeps = 3;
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
