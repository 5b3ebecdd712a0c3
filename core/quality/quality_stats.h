#pragma once

#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "core/mesh/tri_mesh.h"
#include "core/quality/triangle_quality.h"

// A metric over a whole mesh: per-triangle values, histograms and summaries.
namespace fm {

// The target element size at a point, for the size ratio.
using TargetSizeAt = std::function<double(const Vec2&)>;

// One value per triangle. The size ratio uses targetAt at the triangle's centroid; without it
// the size ratio is undefined (NaN) for every triangle.
std::vector<double> qualityValues(const TriMesh& mesh, Metric metric,
                                  const TargetSizeAt& targetAt = {});

// Per triangle: 1 when its radius ratio is below `threshold` (the poor triangles a local
// improvement starts from), else 0.
std::vector<char> trianglesBelow(const TriMesh& mesh, double threshold);

// The range a metric's values fall in by construction (radius ratio [0, 1], min angle [0, 60],
// max angle [60, 180]); none for the unbounded aspect and size ratios.
std::optional<std::pair<double, double>> naturalRange(Metric metric);

// Where "poor" starts: radius ratio < 0.5, min angle < 30, max angle > 120, aspect > 2,
// size ratio > 1.5.
double defaultThreshold(Metric metric);

struct QualityHistogram {
  double lo = 0.0;  // bins split [lo, hi] evenly; the last bin includes hi
  double hi = 1.0;
  std::vector<int> counts;
  std::vector<std::vector<int>> triangles;  // the triangle ids in each bin, ascending
  int below = 0;      // values < lo (a clockwise triangle's negative radius ratio, say)
  int above = 0;      // values > hi, +infinity included
  int undefined = 0;  // NaN values

  int bins() const { return static_cast<int>(counts.size()); }
  double binWidth() const { return counts.empty() ? 0.0 : (hi - lo) / bins(); }
  double binStart(int bin) const { return lo + bin * binWidth(); }
  // The bin a value falls in, or -1 outside [lo, hi] or NaN.
  int binOf(double value) const;
};

// bins >= 1. The range defaults to the metric's natural range, else to the finite values' own
// range (a single value v gives [v, v + 1]).
QualityHistogram qualityHistogram(const std::vector<double>& values, Metric metric, int bins,
                                  std::optional<std::pair<double, double>> range = {});

struct QualitySummary {
  int count = 0;      // values summarised (NaN excluded)
  int undefined = 0;  // NaN values
  double min = 0.0, mean = 0.0, max = 0.0;
  // Percentiles with linear interpolation between ranks (p50 is the median).
  double p1 = 0.0, p5 = 0.0, p50 = 0.0, p95 = 0.0;
  double threshold = 0.0;
  int belowThreshold = 0;  // values < threshold
  int aboveThreshold = 0;  // values > threshold
  // The values on the poor side of the threshold for this metric.
  int worse(Metric metric) const {
    return higherIsBetter(metric) ? belowThreshold : aboveThreshold;
  }
};

// All zero (count 0) for no values.
QualitySummary summarizeQuality(const std::vector<double>& values, double threshold);

// The percentile p in [0, 100] of ascending values, interpolating linearly between ranks.
double percentile(const std::vector<double>& sorted, double p);

}  // namespace fm
