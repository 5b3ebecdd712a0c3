#pragma once

#include <memory>
#include <optional>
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
  // More than 1: the stages run again, round after round (at most this many), while a round
  // raises the worst plus the mean radius ratio; the run ends on the best mesh a stage left,
  // one that no later stage beat in both the worst and the mean radius ratio.
  // Flips and smoothing alternate this way, as Gmsh's optimiser does: each undoes what holds
  // the other back.
  int maxRounds = 1;
};

// Runs its stages one after the other as one operation, on a mesh of its own. Each stage's
// operation is built when the stage starts, on the mesh the previous stage leaves (the mesh is
// moved from stage to stage, never copied); the last one keeps it when done. A clone is an
// independent copy in the same state, so a StepTimeline steps, rewinds and scrubs an improvement
// like a mesher.
class Improvement : public Operation {
 public:
  Improvement(TriMesh mesh, ImproveOptions options);

  StepEvent step() override;
  // Up to `limit` steps at once (a smoothing's colour on the run's threads), the same as as many
  // step() calls; one step while recording. Returns how many.
  std::int64_t stepMany(std::int64_t limit);
  bool done() const override { return !stage() || stage()->done(); }
  double progress() const override;
  const TriMesh& mesh() const override;
  void setRecording(bool on) override;
  std::unique_ptr<Operation> clone() const override { return std::make_unique<Improvement>(*this); }

  // The stage being run (the number of stages once done).
  int stageIndex() const { return static_cast<int>(done() ? started_ : started_ - 1); }
  // Quality at construction, quality now, and the counts of all stages so far, with the
  // quality before and after each stage started so far.
  ImproveReport report() const;
  // Moves the mesh out as it is now (the batch path's result, without a copy); the improvement
  // is done and is not stepped again.
  TriMesh releaseMesh();

 private:
  using Stage = std::variant<std::monostate, Smoothing, EdgeFlipping, MeshCleanup>;
  // The stage's operation: the running one, or the last one once done; null without stages.
  const ImproveOperation* stage() const;
  ImproveOperation* stage();
  void startNextStage();
  void finishStage();
  // At the end of a round: keeps the mesh if it is the best so far, and starts another round
  // when this one gained; false when the run is over.
  bool startNextRound();

  TriMesh mesh_;  // the mesh before the first stage (and without stages); the stage has it
  ImproveOptions options_;
  size_t started_ = 0;  // stages started so far
  Stage current_;
  bool recording_ = false;
  ImproveCounts finished_;
  QualitySnapshot before_;
  std::int64_t steps_ = 0;
  std::int64_t stageFirstStep_ = 0;
  std::vector<StageReport> stages_;  // `after` and `counts` are filled when a stage finishes
  int round_ = 0;
  QualitySnapshot roundStart_;           // maxRounds > 1: the quality the round started from
  std::shared_ptr<const TriMesh> best_;  // the best mesh a round left, shared by clones
  QualitySnapshot bestQuality_;
  std::optional<QualitySnapshot> final_;  // once done: the quality of the mesh it ends with
};

// Runs every stage to the end on `mesh` (moved into the improvement and back, not copied) and
// reports, with the wall-clock time. A cancelled run leaves the mesh as far as it got.
ImproveReport improveMesh(TriMesh& mesh, const ImproveOptions& options,
                          const CancelToken& cancel = {}, const ProgressSink& progress = {});

}  // namespace fm
