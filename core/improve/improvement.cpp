#include "core/improve/improvement.h"

#include <chrono>

namespace fm {

std::string stageName(const ImproveStage& stage) {
  if (const auto* smoothing = std::get_if<SmoothingOptions>(&stage))
    return std::string(smoothingMethodName(smoothing->method)) + " smoothing";
  if (const auto* flips = std::get_if<FlipOptions>(&stage))
    return std::string(flipCriterionName(flips->criterion)) + " flips";
  return "cleanup";
}

Improvement::Improvement(TriMesh& mesh, ImproveOptions options)
    : mesh_(mesh), options_(std::move(options)) {
  if (!mesh_.hasAdjacency()) mesh_.buildAdjacency();
  before_ = measureQuality(mesh_, options_.reportThreshold);
  startNextStage();
}

void Improvement::startNextStage() {
  current_.reset();
  while (started_ < options_.stages.size()) {
    const ImproveStage& stage = options_.stages[started_++];
    // A stage starts from the quality the previous one left.
    stages_.push_back({stageName(stage), stages_.empty() ? before_ : stages_.back().after, {}, 0});
    stageFirstStep_ = steps_;
    if (const auto* smoothing = std::get_if<SmoothingOptions>(&stage))
      current_ = std::make_unique<Smoothing>(mesh_, *smoothing);
    else if (const auto* flips = std::get_if<FlipOptions>(&stage))
      current_ = std::make_unique<EdgeFlipping>(mesh_, *flips);
    else
      current_ = std::make_unique<MeshCleanup>(mesh_, std::get<CleanupOptions>(stage));
    if (!current_->done()) return;
    finishStage();
  }
}

void Improvement::finishStage() {
  StageReport& stage = stages_.back();
  stage.counts = current_->counts();
  stage.steps = steps_ - stageFirstStep_;
  // Nothing changed in a stage without steps: its quality is the one it started from.
  stage.after = stage.steps > 0 ? measureQuality(mesh_, options_.reportThreshold) : stage.before;
  finished_ += stage.counts;
  current_.reset();
}

StepEvent Improvement::step() {
  StepEvent event = current_->step();
  ++steps_;
  if (current_->done()) {
    finishStage();
    startNextStage();
  }
  return event;
}

double Improvement::progress() const {
  if (!current_ || options_.stages.empty()) return 1.0;
  return (static_cast<double>(started_ - 1) + current_->progress()) /
         static_cast<double>(options_.stages.size());
}

ImproveReport Improvement::report() const {
  ImproveReport report;
  report.before = before_;
  report.after = measureQuality(mesh_, options_.reportThreshold);
  report.counts = finished_;
  report.steps = steps_;
  report.stages = stages_;
  if (current_) {
    report.counts += current_->counts();
    StageReport& running = report.stages.back();
    running.after = report.after;
    running.counts = current_->counts();
    running.steps = steps_ - stageFirstStep_;
  }
  return report;
}

ImproveReport improveMesh(TriMesh& mesh, const ImproveOptions& options, const CancelToken& cancel,
                          const ProgressSink& progress) {
  const auto start = std::chrono::steady_clock::now();
  Improvement improvement(mesh, options);
  runToEnd(improvement, cancel, progress);
  ImproveReport report = improvement.report();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace fm
