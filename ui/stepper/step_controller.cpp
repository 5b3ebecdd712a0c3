#include "ui/stepper/step_controller.h"

#include <algorithm>
#include <limits>

namespace fm::ui {

namespace {
constexpr std::int64_t kEnd = std::numeric_limits<std::int64_t>::max() / 2;
// A run-to slice checks the clock every this many steps.
constexpr std::int64_t kSliceChunk = 16;
}  // namespace

StepController::StepController(QObject* parent) : QObject(parent) {
  frameTimer_.setInterval(kFrameMs);
  connect(&frameTimer_, &QTimer::timeout, this, &StepController::onFrame);
}

StepController::~StepController() = default;

void StepController::start(StepTimeline::Factory factory, const TimelineOptions& options) {
  setMode(Mode::Idle);
  timeline_ = std::make_unique<StepTimeline>(std::move(factory), options);
  emit started();
  emit stepped();
}

void StepController::stop() {
  if (!timeline_) return;
  setMode(Mode::Idle);
  timeline_.reset();
  emit stopped();
}

std::int64_t StepController::knownLength() const {
  if (!timeline_) return 0;
  if (timeline_->end()) return *timeline_->end();
  return std::max(timeline_->furthest(), timeline_->operation().plannedSteps());
}

void StepController::setMode(Mode mode) {
  if (mode == mode_) return;
  const bool wasRunning = mode_ != Mode::Idle;
  mode_ = mode;
  if (mode_ == Mode::Idle) {
    frameTimer_.stop();
  } else {
    owed_ = 0.0;
    playClock_.start();
    frameTimer_.start();
  }
  if (wasRunning != (mode_ != Mode::Idle)) emit runningChanged(mode_ != Mode::Idle);
}

bool StepController::takeSteps(std::int64_t count) {
  if (!check_) {
    timeline_->advance(count);
    return false;
  }
  bool refused = false;
  timeline_->advance(count, [&](const StepEvent& event) {
    if (check_(event)) return true;
    refused = true;
    return false;
  });
  return refused;
}

void StepController::report(std::int64_t before, bool checkHalted) {
  lastFrameSteps_ = timeline_->position() - before;
  emit stepped();
  if (checkHalted) {
    setMode(Mode::Idle);
    emit halted(timeline_->position());
  } else if (timeline_->done()) {
    setMode(Mode::Idle);
    emit finished();
  } else if (mode_ == Mode::Running && timeline_->position() >= target_) {
    setMode(Mode::Idle);
  }
}

void StepController::step() {
  stepMany(1);
}

void StepController::stepMany(int count) {
  if (!timeline_ || timeline_->done() || count <= 0) return;
  setMode(Mode::Idle);
  const std::int64_t before = timeline_->position();
  report(before, takeSteps(count));
}

void StepController::play() {
  if (!timeline_ || timeline_->done()) return;
  setMode(Mode::Playing);
}

void StepController::pause() {
  setMode(Mode::Idle);
}

void StepController::togglePlay() {
  if (playing())
    pause();
  else
    play();
}

void StepController::setSpeed(double stepsPerSecond) {
  speed_ = std::clamp(stepsPerSecond, kMinSpeed, kMaxSpeed);
}

void StepController::runToEnd() {
  runTo(kEnd);
}

void StepController::runTo(qint64 step) {
  if (!timeline_) return;
  if (step <= timeline_->position()) {
    seek(step);
    return;
  }
  if (timeline_->done()) return;
  target_ = step;
  setMode(Mode::Running);
  onFrame();
}

void StepController::back() {
  if (!timeline_ || timeline_->position() == 0) return;
  seek(timeline_->position() - 1);
}

void StepController::reset() {
  seek(0);
}

void StepController::seek(qint64 step) {
  if (!timeline_) return;
  setMode(Mode::Idle);
  timeline_->seek(step);
  lastFrameSteps_ = 0;
  emit stepped();
}

void StepController::onFrame() {
  if (!timeline_) return;
  if (mode_ == Mode::Playing) {
    // Steps owed since the last frame at the chosen speed: several per frame when fast.
    const double seconds = static_cast<double>(playClock_.restart()) / 1000.0;
    owed_ += speed_ * std::max(seconds, 0.0);
    // The first frame of a slow play steps at once rather than waiting a whole period.
    if (owed_ < 1.0 && timeline_->position() == 0) owed_ = 1.0;
    const auto count = static_cast<std::int64_t>(owed_);
    if (count == 0) return;
    owed_ -= static_cast<double>(count);
    // Steps that do not fit in a frame's time are dropped rather than owed: faster than the
    // machine can step and draw means as fast as it can, with the GUI still live.
    QElapsedTimer slice;
    slice.start();
    const std::int64_t before = timeline_->position();
    bool refused = false;
    std::int64_t left = count;
    while (!refused && left > 0 && !timeline_->done() && slice.elapsed() < kFrameMs) {
      const std::int64_t chunk = std::min(kSliceChunk, left);
      refused = takeSteps(chunk);
      left -= chunk;
    }
    report(before, refused);
    return;
  }
  if (mode_ == Mode::Running) {
    // As many steps as fit in one frame's time, then a redraw.
    QElapsedTimer slice;
    slice.start();
    const std::int64_t before = timeline_->position();
    bool refused = false;
    while (!refused && !timeline_->done() && timeline_->position() < target_ &&
           slice.elapsed() < kFrameMs)
      refused = takeSteps(std::min(kSliceChunk, target_ - timeline_->position()));
    report(before, refused);
  }
}

}  // namespace fm::ui
