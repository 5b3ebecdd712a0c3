#pragma once

#include <nlohmann/json.hpp>

#include "core/improve/improve_report.h"

namespace fm::cli {

// The JSON the improve and mesh commands print for an improvement run's report.
nlohmann::ordered_json qualitySnapshotJson(const QualitySnapshot& quality);
// Before, after, the counts and each stage's before, after and counts (no timings).
nlohmann::ordered_json improveReportJson(const ImproveReport& report);

}  // namespace fm::cli
