#include "app/cli/improve_report_json.h"

namespace fm::cli {

namespace {

void addCounts(nlohmann::ordered_json& out, const ImproveCounts& c) {
  out["moves"] = c.moves;
  out["rejected_moves"] = c.rejectedMoves;
  out["sweeps"] = c.sweeps;
  out["flips"] = c.flips;
  out["collapses"] = c.collapses;
  out["vertex_removals"] = c.vertexRemovals;
}

}  // namespace

nlohmann::ordered_json qualitySnapshotJson(const QualitySnapshot& q) {
  return {{"triangles", q.triangles},
          {"min_radius_ratio", q.minRadiusRatio},
          {"mean_radius_ratio", q.meanRadiusRatio},
          {"min_angle", q.minAngle},
          {"max_angle", q.maxAngle},
          {"threshold", q.threshold},
          {"below_threshold", q.belowThreshold},
          {"inverted", q.inverted}};
}

nlohmann::ordered_json improveReportJson(const ImproveReport& report) {
  nlohmann::ordered_json out = {{"before", qualitySnapshotJson(report.before)},
                                {"after", qualitySnapshotJson(report.after)}};
  addCounts(out, report.counts);
  out["steps"] = report.steps;
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();
  for (const StageReport& s : report.stages) {
    nlohmann::ordered_json stage = {{"name", s.name},
                                    {"before", qualitySnapshotJson(s.before)},
                                    {"after", qualitySnapshotJson(s.after)}};
    addCounts(stage, s.counts);
    stage["steps"] = s.steps;
    stages.push_back(std::move(stage));
  }
  out["stages"] = std::move(stages);
  return out;
}

}  // namespace fm::cli
