// frontmesh-cli quality: the quality summary and histogram of a mesh file.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "core/io/file_io.h"
#include "core/quality/quality_stats.h"

namespace fm::cli {

namespace {

constexpr int kMaxBins = 1000;

std::string shortNumber(double v) {
  if (std::isnan(v)) return "undefined";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

std::string percent(int part, int whole) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f%%", whole > 0 ? 100.0 * part / whole : 0.0);
  return buffer;
}

nlohmann::ordered_json numberJson(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

int runQuality(const Arguments& args) {
  const std::string input = args.positionals().at(0);
  const std::string name = args.value("--metric", std::string(metricName(Metric::RadiusRatio)));
  const auto metric = parseMetric(name);
  if (!metric)
    throw UsageError(
        "--metric must be radius-ratio, min-angle, max-angle, aspect or size-ratio, "
        "not '" +
        name + "'");
  const int bins = args.integer("--bins", 10);
  if (bins < 1 || bins > kMaxBins)
    throw UsageError("--bins must be between 1 and " + std::to_string(kMaxBins));
  const double threshold = args.number("--threshold", defaultThreshold(*metric));
  if (!std::isfinite(threshold)) throw UsageError("--threshold must be a finite number");
  TargetSizeAt targetAt;
  if (*metric == Metric::SizeRatio) {
    if (!args.has("--target")) throw UsageError("--metric size-ratio needs --target H");
    const double target = args.number("--target", 0.0);
    if (!(target > 0) || !std::isfinite(target))
      throw UsageError("--target must be a positive number");
    targetAt = [target](const Vec2&) { return target; };
  } else if (args.has("--target")) {
    throw UsageError("--target applies to --metric size-ratio only");
  }

  const Project project = readFile(input);
  if (!project.mesh || project.mesh->numTriangles() == 0) {
    std::cerr << "frontmesh-cli quality: " << input
              << ": holds no triangles (a domain file? mesh it first)\n";
    return kExitBadInput;
  }
  const TriMesh& mesh = *project.mesh;
  const std::vector<double> values = qualityValues(mesh, *metric, targetAt);
  const QualitySummary summary = summarizeQuality(values, threshold);
  const QualityHistogram histogram = qualityHistogram(values, *metric, bins);
  const bool higher = higherIsBetter(*metric);

  if (args.has("--json")) {
    nlohmann::ordered_json binList = nlohmann::ordered_json::array();
    for (int b = 0; b < histogram.bins(); ++b)
      binList.push_back(
          {{"from", histogram.binStart(b)},
           {"to", b + 1 == histogram.bins() ? histogram.hi : histogram.binStart(b + 1)},
           {"count", histogram.counts[static_cast<size_t>(b)]}});
    const nlohmann::ordered_json out = {{"file", input},
                                        {"metric", std::string(metricName(*metric))},
                                        {"higher_is_better", higher},
                                        {"triangles", mesh.numTriangles()},
                                        {"summary",
                                         {{"count", summary.count},
                                          {"undefined", summary.undefined},
                                          {"min", numberJson(summary.min)},
                                          {"mean", numberJson(summary.mean)},
                                          {"max", numberJson(summary.max)},
                                          {"p1", numberJson(summary.p1)},
                                          {"p5", numberJson(summary.p5)},
                                          {"p50", numberJson(summary.p50)},
                                          {"p95", numberJson(summary.p95)},
                                          {"threshold", threshold},
                                          {"below_threshold", summary.belowThreshold},
                                          {"above_threshold", summary.aboveThreshold},
                                          {"worse_than_threshold", summary.worse(*metric)}}},
                                        {"histogram",
                                         {{"lo", histogram.lo},
                                          {"hi", histogram.hi},
                                          {"bins", std::move(binList)},
                                          {"below_range", histogram.below},
                                          {"above_range", histogram.above},
                                          {"undefined", histogram.undefined}}}};
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }

  std::cout << input << ": " << mesh.numTriangles() << " triangles, " << metricName(*metric) << " ("
            << (higher ? "higher" : "lower") << " is better)\n";
  if (summary.count > 0) {
    std::cout << "  min " << shortNumber(summary.min) << "   mean " << shortNumber(summary.mean)
              << "   max " << shortNumber(summary.max) << "\n";
    std::cout << "  p1 " << shortNumber(summary.p1) << "   p5 " << shortNumber(summary.p5)
              << "   p50 " << shortNumber(summary.p50) << "   p95 " << shortNumber(summary.p95)
              << "\n";
    std::cout << "  " << (higher ? "below " : "above ") << shortNumber(threshold) << ": "
              << summary.worse(*metric) << " (" << percent(summary.worse(*metric), summary.count)
              << ")\n";
  }
  if (summary.undefined > 0) std::cout << "  undefined: " << summary.undefined << "\n";

  constexpr int kBarWidth = 40;
  const int tallest =
      std::max(1, *std::max_element(histogram.counts.begin(), histogram.counts.end()));
  std::vector<std::string> labels;
  size_t labelWidth = 0;
  for (int b = 0; b < histogram.bins(); ++b) {
    const bool last = b + 1 == histogram.bins();
    std::string label = "[";
    label += shortNumber(histogram.binStart(b));
    label += ", ";
    label += shortNumber(last ? histogram.hi : histogram.binStart(b + 1));
    label += last ? "]" : ")";
    labelWidth = std::max(labelWidth, label.size());
    labels.push_back(std::move(label));
  }
  const int countWidth = static_cast<int>(std::to_string(tallest).size());
  if (histogram.below > 0)
    std::cout << "  below " << shortNumber(histogram.lo) << ": " << histogram.below << "\n";
  for (int b = 0; b < histogram.bins(); ++b) {
    const int count = histogram.counts[static_cast<size_t>(b)];
    const int bar = count == 0 ? 0 : std::max(1, count * kBarWidth / tallest);
    std::cout << "  " << std::left << std::setw(static_cast<int>(labelWidth))
              << labels[static_cast<size_t>(b)] << " " << std::right << std::setw(countWidth)
              << count;
    if (bar > 0) std::cout << " " << std::string(static_cast<size_t>(bar), '#');
    std::cout << "\n";
  }
  if (histogram.above > 0)
    std::cout << "  above " << shortNumber(histogram.hi) << ": " << histogram.above << "\n";
  return kExitOk;
}

}  // namespace

Command qualityCommand() {
  CommandSpec spec{
      .name = "quality",
      .positionals = "MESH",
      .summary = "print the quality summary and histogram of a mesh",
      .minPositionals = 1,
      .maxPositionals = 1,
      .options = {{"--metric", "NAME",
                   "radius-ratio (default), min-angle, max-angle, aspect or size-ratio"},
                  {"--bins", "N", "histogram bins (10)"},
                  {"--threshold", "T",
                   "count triangles worse than T (0.5, 30, 120, 2 or 1.5 by metric)"},
                  {"--target", "H", "target edge length for size-ratio"},
                  {"--json", "", "print everything as one JSON object"}},
      .details =
          "radius-ratio is 2 r_in / R_circ (1 equilateral, 0 degenerate, negative if clockwise);\n"
          "angles are in degrees; aspect is the longest edge over the shortest altitude\n"
          "(2/sqrt(3) at best); size-ratio is the mean edge length over --target. Percentiles\n"
          "interpolate between ranks. The histogram spans [0, 1], [0, 60] or [60, 180] for the\n"
          "bounded metrics and the values' own range otherwise. In JSON, a value that is not a\n"
          "finite number (the aspect of a degenerate triangle) is null.",
  };
  return {spec, runQuality};
}

}  // namespace fm::cli
