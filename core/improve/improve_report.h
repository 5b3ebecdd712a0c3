#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace fm {

// The default quality threshold of the reports: triangles with a radius ratio below it count
// as poor.
inline constexpr double kPoorRadiusRatio = 0.5;

// A mesh's quality at one moment, as an improvement report shows it.
struct QualitySnapshot {
  int triangles = 0;
  double minRadiusRatio = 0.0;
  double meanRadiusRatio = 0.0;
  double minAngle = 0.0;  // degrees, over all triangles
  double maxAngle = 0.0;  // degrees, over all triangles
  double threshold = kPoorRadiusRatio;
  int belowThreshold = 0;  // triangles with radius ratio < threshold
  int inverted = 0;        // triangles that are not strictly counter-clockwise (exact test)
};

QualitySnapshot measureQuality(const TriMesh& mesh, double threshold = kPoorRadiusRatio);

// What an improvement operation did.
struct ImproveCounts {
  std::int64_t moves = 0;          // vertex moves applied
  std::int64_t rejectedMoves = 0;  // vertex moves tried and refused
  std::int64_t flips = 0;
  std::int64_t collapses = 0;       // tiny edges collapsed
  std::int64_t vertexRemovals = 0;  // valence-3 interior vertices removed
  std::int64_t sweeps = 0;          // smoothing sweeps completed

  ImproveCounts& operator+=(const ImproveCounts& other);
};

// One stage of a run (a smoothing, a flip pass, the cleanup): the quality before and after it.
struct StageReport {
  std::string name;  // "smart smoothing", "delaunay flips", "cleanup"
  QualitySnapshot before;
  QualitySnapshot after;
  ImproveCounts counts;
  std::int64_t steps = 0;
};

struct ImproveReport {
  QualitySnapshot before;
  QualitySnapshot after;
  ImproveCounts counts;
  std::int64_t steps = 0;
  double seconds = 0.0;
  std::vector<StageReport> stages;  // in the order they ran; the last may still be running
};

}  // namespace fm
