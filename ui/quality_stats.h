#pragma once

#include <vector>

#include "core/mesh/tri_mesh.h"
#include "core/quality/triangle_quality.h"

// Per-triangle quality values of a mesh, their histogram and summary, for the Quality dock.
namespace fm::ui {

std::vector<double> triangleQualities(const TriMesh& mesh, Metric metric);

struct QualityHistogram {
  double low = 0.0;
  double high = 1.0;
  std::vector<int> counts;  // bins of equal width over [low, high]
  int bins() const { return static_cast<int>(counts.size()); }
  double binWidth() const { return counts.empty() ? 0.0 : (high - low) / bins(); }
  double binLow(int bin) const { return low + bin * binWidth(); }
  double binHigh(int bin) const { return bin + 1 == bins() ? high : low + (bin + 1) * binWidth(); }
};

// Values below low or above high count in the first or last bin; a NaN value (a degenerate
// triangle) counts at the bad end of the metric, so the counts always add up to values.size().
// `bins` is at least 1.
QualityHistogram makeHistogram(const std::vector<double>& values, double low, double high, int bins,
                               Metric metric);
// The bin a value falls in, by the same rule.
int histogramBin(const QualityHistogram& histogram, double value, Metric metric);

struct QualitySummary {
  double min = 0.0;
  double mean = 0.0;
  double max = 0.0;
  int count = 0;  // finite values
};
QualitySummary summarize(const std::vector<double>& values);

// The n worst triangles (lowest values first when higher is better, highest first otherwise).
std::vector<int> worstTriangles(const std::vector<double>& values, Metric metric, int n);

}  // namespace fm::ui
