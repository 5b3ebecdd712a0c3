#pragma once

#include "core/mesh/tri_mesh.h"
#include "core/pipeline/mesh_pipeline.h"
#include "core/quality/quality_stats.h"

namespace fm::ui {

// The figures the compare view's table lists for one mesh, from the core's quality measures.
struct CompareStats {
  int triangles = 0;
  int points = 0;
  double milliseconds = 0.0;  // the run's validation, sizing, meshing and cleanup
  double minRho = 0.0;        // radius ratio
  double meanRho = 0.0;
  double minAngle = 0.0;  // degrees, over all triangles
  double maxAngle = 0.0;
  int poorRho = 0;     // triangles with a radius ratio below 0.5
  int smallAngle = 0;  // triangles with an angle below 30 degrees
};

inline constexpr double kComparePoorRho = 0.5;
inline constexpr double kCompareSmallAngle = 30.0;

CompareStats compareStats(const TriMesh& mesh, const PhaseTimes& seconds);

// The radius-ratio histogram the view overlays (the same bins for every mesh).
QualityHistogram compareHistogram(const TriMesh& mesh);
inline constexpr int kCompareHistogramBins = 20;

}  // namespace fm::ui
