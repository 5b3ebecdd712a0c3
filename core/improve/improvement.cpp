#include "core/improve/improvement.h"

#include <chrono>

namespace fm {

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
    if (const auto* smoothing = std::get_if<SmoothingOptions>(&stage))
      current_ = std::make_unique<Smoothing>(mesh_, *smoothing);
    else if (const auto* flips = std::get_if<FlipOptions>(&stage))
      current_ = std::make_unique<EdgeFlipping>(mesh_, *flips);
    else
      current_ = std::make_unique<MeshCleanup>(mesh_, std::get<CleanupOptions>(stage));
    if (!current_->done()) return;
    finished_ += current_->counts();
    current_.reset();
  }
}

StepEvent Improvement::step() {
  StepEvent event = current_->step();
  ++steps_;
  if (current_->done()) {
    finished_ += current_->counts();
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
  if (current_) report.counts += current_->counts();
  report.steps = steps_;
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
