#include "core/quality/quality_stats.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace fm {

namespace {

// Ascending, in linear time: a least-significant-digit radix sort on keys that order as the
// values do (no NaN; -0 is taken as 0), eleven bits a pass, skipping the digits every value
// shares (the sign and most of the exponent, for values of one range).
void sortValues(std::vector<double>& values) {
  const size_t n = values.size();
  if (n < (1 << 12)) {
    std::sort(values.begin(), values.end());
    return;
  }
  constexpr std::uint64_t kSign = std::uint64_t{1} << 63;
  std::vector<std::uint64_t> keys(n), buffer(n);
  for (size_t i = 0; i < n; ++i) {
    const auto bits = std::bit_cast<std::uint64_t>(values[i] == 0 ? 0.0 : values[i]);
    keys[i] = bits & kSign ? ~bits : bits | kSign;
  }
  constexpr int kBits = 11;
  constexpr size_t kDigits = size_t{1} << kBits;
  std::vector<size_t> count(kDigits);
  for (int shift = 0; shift < 64; shift += kBits) {
    std::fill(count.begin(), count.end(), 0);
    for (std::uint64_t k : keys) ++count[(k >> shift) & (kDigits - 1)];
    if (count[(keys[0] >> shift) & (kDigits - 1)] == n) continue;  // one digit for all
    size_t sum = 0;
    for (size_t& c : count) sum += std::exchange(c, sum);
    for (std::uint64_t k : keys) buffer[count[(k >> shift) & (kDigits - 1)]++] = k;
    keys.swap(buffer);
  }
  for (size_t i = 0; i < n; ++i)
    values[i] = std::bit_cast<double>(keys[i] & kSign ? keys[i] & ~kSign : ~keys[i]);
}

}  // namespace

std::vector<double> qualityValues(const TriMesh& mesh, Metric metric,
                                  const TargetSizeAt& targetAt) {
  std::vector<double> values(mesh.triangles.size());
  auto evaluateRange = [&](size_t begin, size_t end) {
    for (size_t t = begin; t < end; ++t) {
      const Triangle& tri = mesh.triangles[t];
      const Vec2& a = mesh.point(tri[0]);
      const Vec2& b = mesh.point(tri[1]);
      const Vec2& c = mesh.point(tri[2]);
      double target = std::numeric_limits<double>::quiet_NaN();
      if (metric == Metric::SizeRatio && targetAt) target = targetAt((a + b + c) / 3.0);
      values[t] = metric == Metric::SizeRatio && !(target > 0)
                      ? std::numeric_limits<double>::quiet_NaN()
                      : evaluate(metric, a, b, c, target);
    }
  };
  // Each value on its own: the same on any number of threads. The size field may not be safe
  // to call from several threads, so the size ratio stays on this one.
  if (metric == Metric::SizeRatio) {
    evaluateRange(0, values.size());
  } else {
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, values.size(), 1 << 14),
        [&](const tbb::blocked_range<size_t>& r) { evaluateRange(r.begin(), r.end()); });
  }
  return values;
}

std::vector<char> trianglesBelow(const TriMesh& mesh, double threshold) {
  std::vector<char> below(mesh.triangles.size());
  // Each flag on its own: the same on any number of threads.
  tbb::parallel_for(tbb::blocked_range<size_t>(0, below.size(), 1 << 14),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t t = r.begin(); t < r.end(); ++t) {
                        const Triangle& tri = mesh.triangles[t];
                        below[t] = radiusRatio(mesh.point(tri[0]), mesh.point(tri[1]),
                                               mesh.point(tri[2])) < threshold;
                      }
                    });
  return below;
}

std::optional<std::pair<double, double>> naturalRange(Metric metric) {
  switch (metric) {
    case Metric::RadiusRatio:
      return std::make_pair(0.0, 1.0);
    case Metric::MinAngle:
      return std::make_pair(0.0, 60.0);
    case Metric::MaxAngle:
      return std::make_pair(60.0, 180.0);
    case Metric::AspectRatio:
    case Metric::SizeRatio:
      return std::nullopt;
  }
  return std::nullopt;
}

double defaultThreshold(Metric metric) {
  switch (metric) {
    case Metric::RadiusRatio:
      return 0.5;
    case Metric::MinAngle:
      return 30.0;
    case Metric::MaxAngle:
      return 120.0;
    case Metric::AspectRatio:
      return 2.0;
    case Metric::SizeRatio:
      return 1.5;
  }
  return 0.0;
}

int QualityHistogram::binOf(double value) const {
  if (!(value >= lo && value <= hi) || counts.empty()) return -1;
  if (hi <= lo) return 0;
  const int bin = static_cast<int>((value - lo) / (hi - lo) * bins());
  return std::clamp(bin, 0, bins() - 1);
}

QualityHistogram qualityHistogram(const std::vector<double>& values, Metric metric, int bins,
                                  std::optional<std::pair<double, double>> range) {
  QualityHistogram h;
  bins = std::max(bins, 1);
  if (!range) range = naturalRange(metric);
  if (!range) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double v : values)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (lo > hi) lo = 0, hi = 1;  // no finite values at all
    if (lo == hi) hi = lo + 1;
    range = std::make_pair(lo, hi);
  }
  h.lo = range->first;
  h.hi = range->second;
  h.counts.assign(static_cast<size_t>(bins), 0);
  h.triangles.assign(static_cast<size_t>(bins), {});
  for (size_t t = 0; t < values.size(); ++t) {
    const double v = values[t];
    if (std::isnan(v)) {
      ++h.undefined;
    } else if (v < h.lo) {
      ++h.below;
    } else if (v > h.hi) {
      ++h.above;
    } else {
      const auto bin = static_cast<size_t>(h.binOf(v));
      ++h.counts[bin];
      h.triangles[bin].push_back(static_cast<int>(t));
    }
  }
  return h;
}

double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double position =
      std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<size_t>(std::floor(position));
  const size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  if (fraction == 0 || sorted[below] == sorted[above]) return sorted[below];
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

QualitySummary summarizeQuality(const std::vector<double>& values, double threshold) {
  QualitySummary s;
  s.threshold = threshold;
  std::vector<double> sorted;
  sorted.reserve(values.size());
  for (double v : values) {
    if (std::isnan(v)) {
      ++s.undefined;
      continue;
    }
    sorted.push_back(v);
    s.belowThreshold += v < threshold;
    s.aboveThreshold += v > threshold;
  }
  s.count = static_cast<int>(sorted.size());
  if (sorted.empty()) return s;
  sortValues(sorted);
  double sum = 0;
  for (double v : sorted) sum += v;
  s.min = sorted.front();
  s.max = sorted.back();
  s.mean = sum / static_cast<double>(sorted.size());
  s.p1 = percentile(sorted, 1);
  s.p5 = percentile(sorted, 5);
  s.p50 = percentile(sorted, 50);
  s.p95 = percentile(sorted, 95);
  return s;
}

}  // namespace fm
