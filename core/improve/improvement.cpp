#include "core/improve/improvement.h"

#include <chrono>
#include <type_traits>
#include <utility>

namespace fm {

std::string stageName(const ImproveStage& stage) {
  if (const auto* smoothing = std::get_if<SmoothingOptions>(&stage))
    return std::string(smoothingMethodName(smoothing->method)) + " smoothing";
  if (const auto* flips = std::get_if<FlipOptions>(&stage))
    return std::string(flipCriterionName(flips->criterion)) + " flips";
  return "cleanup";
}

Improvement::Improvement(TriMesh mesh, ImproveOptions options)
    : mesh_(std::move(mesh)), options_(std::move(options)) {
  if (!mesh_.hasAdjacency()) mesh_.buildAdjacency();
  before_ = measureQuality(mesh_, options_.reportThreshold);
  roundStart_ = bestQuality_ = before_;
  if (options_.maxRounds > 1) best_ = std::make_shared<const TriMesh>(mesh_);
  startNextStage();
}

namespace {

// What a round must gain, in worst plus mean radius ratio, for another round to start.
constexpr double kRoundGain = 1e-5;

double score(const QualitySnapshot& q) {
  return q.inverted > 0 ? -1.0 : q.minRadiusRatio + q.meanRadiusRatio;
}

// a is at least as good as b in the worst and in the mean radius ratio, and better in one.
bool dominates(const QualitySnapshot& a, const QualitySnapshot& b) {
  return a.inverted <= b.inverted && a.minRadiusRatio >= b.minRadiusRatio &&
         a.meanRadiusRatio >= b.meanRadiusRatio &&
         (a.minRadiusRatio > b.minRadiusRatio || a.meanRadiusRatio > b.meanRadiusRatio);
}

}  // namespace

bool Improvement::startNextRound() {
  if (options_.maxRounds <= 1 || options_.stages.empty()) return false;
  ImproveOperation* running = stage();
  // The round's last stage has just finished and measured the mesh.
  const QualitySnapshot now = running && !stages_.empty() ? stages_.back().after : before_;
  const bool gained = score(now) > score(roundStart_) + kRoundGain;
  if (gained && ++round_ < options_.maxRounds) {
    roundStart_ = now;
    started_ = 0;
    return true;
  }
  // Over: end on the best mesh (what came after it is undone, back to the input if need be).
  if (best_ && running &&
      !(now.minRadiusRatio >= bestQuality_.minRadiusRatio &&
        now.meanRadiusRatio >= bestQuality_.meanRadiusRatio)) {
    running->releaseMesh();
    mesh_ = *best_;
    current_.emplace<std::monostate>();
    final_ = bestQuality_;
  }
  best_.reset();
  return false;
}

const ImproveOperation* Improvement::stage() const {
  return std::visit(
      [](const auto& s) -> const ImproveOperation* {
        if constexpr (std::is_same_v<std::decay_t<decltype(s)>, std::monostate>)
          return nullptr;
        else
          return &s;
      },
      current_);
}

ImproveOperation* Improvement::stage() {
  return const_cast<ImproveOperation*>(std::as_const(*this).stage());
}

const TriMesh& Improvement::mesh() const {
  const ImproveOperation* running = stage();
  return running ? running->mesh() : mesh_;
}

void Improvement::setRecording(bool on) {
  recording_ = on;
  if (ImproveOperation* running = stage()) running->setRecording(on);
}

void Improvement::startNextStage() {
  while (started_ < options_.stages.size() ||
         (started_ == options_.stages.size() && startNextRound())) {
    const ImproveStage& next = options_.stages[started_++];
    // A stage starts from the quality the previous one left.
    stages_.push_back({stageName(next), stages_.empty() ? before_ : stages_.back().after, {}, 0});
    stageFirstStep_ = steps_;
    ImproveOperation* previous = stage();
    TriMesh mesh = previous ? previous->releaseMesh() : std::exchange(mesh_, {});
    if (const auto* smoothing = std::get_if<SmoothingOptions>(&next))
      current_.emplace<Smoothing>(std::move(mesh), *smoothing);
    else if (const auto* flips = std::get_if<FlipOptions>(&next))
      current_.emplace<EdgeFlipping>(std::move(mesh), *flips);
    else
      current_.emplace<MeshCleanup>(std::move(mesh), std::get<CleanupOptions>(next));
    stage()->setRecording(recording_);
    if (!stage()->done()) return;
    finishStage();
  }
  // Over: the last stage measured what it left, unless a round went back to the best mesh.
  if (!final_) final_ = stages_.empty() ? before_ : stages_.back().after;
}

void Improvement::finishStage() {
  ImproveOperation& running = *stage();
  StageReport& finished = stages_.back();
  finished.counts = running.counts();
  finished.steps = steps_ - stageFirstStep_;
  // Nothing changed in a stage without steps: its quality is the one it started from.
  finished.after = finished.steps > 0 ? measureQuality(running.mesh(), options_.reportThreshold)
                                      : finished.before;
  finished_ += finished.counts;
  // Rounds: the best mesh is one no later stage beats in both the worst and the mean radius
  // ratio, so the run ends at least as good as its first stage alone.
  if (options_.maxRounds > 1 && finished.steps > 0 && dominates(finished.after, bestQuality_)) {
    bestQuality_ = finished.after;
    best_ = std::make_shared<const TriMesh>(running.mesh());
  }
}

StepEvent Improvement::step() {
  ImproveOperation& running = *stage();
  StepEvent event = running.step();
  ++steps_;
  if (running.done()) {
    finishStage();
    startNextStage();
  }
  return event;
}

std::int64_t Improvement::stepMany(std::int64_t limit) {
  auto* smoothing = std::get_if<Smoothing>(&current_);
  if (!smoothing || recording_ || limit <= 1) {
    step();
    return 1;
  }
  const std::int64_t steps = smoothing->stepMany(limit);
  steps_ += steps;
  if (smoothing->done()) {
    finishStage();
    startNextStage();
  }
  return steps;
}

double Improvement::progress() const {
  const ImproveOperation* running = stage();
  if (!running || options_.stages.empty()) return 1.0;
  return (static_cast<double>(started_ - 1) + running->progress()) /
         static_cast<double>(options_.stages.size());
}

ImproveReport Improvement::report() const {
  ImproveReport report;
  report.before = before_;
  report.after = final_ ? *final_ : measureQuality(mesh(), options_.reportThreshold);
  report.counts = finished_;
  report.steps = steps_;
  report.stages = stages_;
  if (const ImproveOperation* running = stage(); running && !running->done()) {
    report.counts += running->counts();
    StageReport& last = report.stages.back();
    last.after = report.after;
    last.counts = running->counts();
    last.steps = steps_ - stageFirstStep_;
  }
  return report;
}

TriMesh Improvement::releaseMesh() {
  if (ImproveOperation* running = stage()) {
    mesh_ = running->releaseMesh();
    current_.emplace<std::monostate>();
  }
  return std::exchange(mesh_, {});
}

ImproveReport improveMesh(TriMesh& mesh, const ImproveOptions& options, const CancelToken& cancel,
                          const ProgressSink& progress) {
  const auto start = std::chrono::steady_clock::now();
  Improvement improvement(std::move(mesh), options);
  // As runToEnd, in batches: a smoothing makes each colour's moves on the run's threads.
  constexpr std::int64_t kBatch = 1 << 14;
  while (!improvement.done() && !cancel.cancelled()) {
    if (progress) progress(improvement.progress());
    for (std::int64_t left = kBatch; left > 0 && !improvement.done();)
      left -= improvement.stepMany(left);
  }
  if (progress && improvement.done()) progress(1.0);
  ImproveReport report = improvement.report();
  mesh = improvement.releaseMesh();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace fm
