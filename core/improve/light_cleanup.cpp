#include "core/improve/light_cleanup.h"

namespace fm {

ImproveOptions lightCleanupPlan(const LightCleanupOptions& options) {
  ImproveOptions plan;
  plan.reportThreshold = options.reportThreshold;
  FlipOptions flips;
  flips.criterion = options.flipCriterion;
  flips.focusBelow = options.flipFocusBelow;
  SmoothingOptions smoothing;
  smoothing.method = SmoothingMethod::Smart;
  smoothing.iterations = options.sweeps;
  smoothing.boundary = options.boundary;
  smoothing.pinned = options.pinned;
  smoothing.focusBelow = options.smoothFocusBelow;
  if (options.flips) plan.stages.emplace_back(std::in_place_type<FlipOptions>, flips);
  if (options.sweeps > 0) plan.stages.emplace_back(std::in_place_type<SmoothingOptions>, smoothing);
  if (options.flips) plan.stages.emplace_back(std::in_place_type<FlipOptions>, flips);
  return plan;
}

ImproveReport lightCleanup(TriMesh& mesh, const LightCleanupOptions& options,
                           const CancelToken& cancel, const ProgressSink& progress) {
  return improveMesh(mesh, lightCleanupPlan(options), cancel, progress);
}

}  // namespace fm
