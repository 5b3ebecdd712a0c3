#include "ui/quality_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace fm::ui {

std::vector<double> triangleQualities(const TriMesh& mesh, Metric metric) {
  std::vector<double> values(static_cast<size_t>(mesh.numTriangles()));
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Triangle& tri = mesh.triangle(t);
    values[static_cast<size_t>(t)] =
        evaluate(metric, mesh.point(tri[0]), mesh.point(tri[1]), mesh.point(tri[2]));
  }
  return values;
}

int histogramBin(const QualityHistogram& h, double value, Metric metric) {
  const int n = h.bins();
  if (n <= 0) return -1;
  if (std::isnan(value)) return higherIsBetter(metric) ? 0 : n - 1;
  const double width = h.high - h.low;
  if (!(width > 0)) return 0;
  const double f = (value - h.low) / width * n;
  if (!(f >= 0)) return 0;
  return std::min(n - 1, static_cast<int>(f));
}

QualityHistogram makeHistogram(const std::vector<double>& values, double low, double high, int bins,
                               Metric metric) {
  QualityHistogram h;
  h.low = low;
  h.high = high;
  h.counts.assign(static_cast<size_t>(std::max(1, bins)), 0);
  for (double v : values) ++h.counts[static_cast<size_t>(histogramBin(h, v, metric))];
  return h;
}

QualitySummary summarize(const std::vector<double>& values) {
  QualitySummary s;
  double sum = 0.0;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -std::numeric_limits<double>::infinity();
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
    sum += v;
    ++s.count;
  }
  if (s.count == 0) return {};
  s.mean = sum / s.count;
  return s;
}

std::vector<int> worstTriangles(const std::vector<double>& values, Metric metric, int n) {
  std::vector<int> ids(values.size());
  std::iota(ids.begin(), ids.end(), 0);
  const bool higher = higherIsBetter(metric);
  // NaN (degenerate) ranks as the worst of all.
  auto key = [&](int t) {
    const double v = values[static_cast<size_t>(t)];
    if (std::isnan(v)) return -std::numeric_limits<double>::infinity();
    return higher ? v : -v;
  };
  const size_t k = std::min(values.size(), static_cast<size_t>(std::max(0, n)));
  std::partial_sort(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(k), ids.end(),
                    [&](int a, int b) { return key(a) < key(b) || (key(a) == key(b) && a < b); });
  ids.resize(k);
  return ids;
}

}  // namespace fm::ui
