#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "core/improve/edge_flipping.h"
#include "core/improve/improve_operation.h"
#include "core/improve/mesh_cleanup.h"
#include "core/improve/smoothing.h"

namespace fm {

// One stage of an improvement run: a smoothing, a flip pass or the local cleanup.
using ImproveStage = std::variant<SmoothingOptions, FlipOptions, CleanupOptions>;

// "smart smoothing", "delaunay flips", "cleanup".
std::string stageName(const ImproveStage& stage);

struct ImproveOptions {
  std::vector<ImproveStage> stages;  // run in order
  double reportThreshold = kPoorRadiusRatio;
};

// Runs its stages one after the other as one operation. Each stage's operation is built when
// the stage starts, so it sees the mesh the previous stages left.
class Improvement : public Operation {
 public:
  Improvement(TriMesh& mesh, ImproveOptions options);

  StepEvent step() override;
  bool done() const override { return current_ == nullptr; }
  double progress() const override;
  const TriMesh& mesh() const override { return mesh_; }

  // The stage being run (the number of stages once done).
  int stageIndex() const { return static_cast<int>(current_ ? started_ - 1 : started_); }
  // Quality at construction, quality now, and the counts of all stages so far, with the
  // quality before and after each stage started so far.
  ImproveReport report() const;

 private:
  void startNextStage();
  void finishStage();

  TriMesh& mesh_;
  ImproveOptions options_;
  size_t started_ = 0;  // stages started so far
  std::unique_ptr<ImproveOperation> current_;
  ImproveCounts finished_;
  QualitySnapshot before_;
  std::int64_t steps_ = 0;
  std::int64_t stageFirstStep_ = 0;
  std::vector<StageReport> stages_;  // `after` and `counts` are filled when a stage finishes
};

// Runs every stage to the end and reports, with the wall-clock time.
ImproveReport improveMesh(TriMesh& mesh, const ImproveOptions& options,
                          const CancelToken& cancel = {}, const ProgressSink& progress = {});

}  // namespace fm
