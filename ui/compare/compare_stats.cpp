#include "ui/compare/compare_stats.h"

namespace fm::ui {

CompareStats compareStats(const TriMesh& mesh, const PhaseTimes& seconds) {
  CompareStats stats;
  stats.triangles = mesh.numTriangles();
  stats.points = mesh.numPoints();
  // The verification is the same check for every mesher; the time is what each one took.
  stats.milliseconds = 1000.0 * (seconds.validate + seconds.sizing + seconds.mesh +
                                 seconds.cleanup + seconds.guarantee);
  const QualitySummary rho =
      summarizeQuality(qualityValues(mesh, Metric::RadiusRatio), kComparePoorRho);
  const QualitySummary minAngle =
      summarizeQuality(qualityValues(mesh, Metric::MinAngle), kCompareSmallAngle);
  const QualitySummary maxAngle =
      summarizeQuality(qualityValues(mesh, Metric::MaxAngle), defaultThreshold(Metric::MaxAngle));
  stats.minRho = rho.min;
  stats.meanRho = rho.mean;
  stats.poorRho = rho.belowThreshold;
  stats.minAngle = minAngle.min;
  stats.smallAngle = minAngle.belowThreshold;
  stats.maxAngle = maxAngle.max;
  return stats;
}

QualityHistogram compareHistogram(const TriMesh& mesh) {
  return qualityHistogram(qualityValues(mesh, Metric::RadiusRatio), Metric::RadiusRatio,
                          kCompareHistogramBins);
}

}  // namespace fm::ui
