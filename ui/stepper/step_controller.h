#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <memory>

#include "core/operation/step_timeline.h"

namespace fm::ui {

// The step controls' engine, for any fm::Operation: step, step N, play at a speed (steps per
// second, batched per frame when it is faster than the frame rate), run to a step or to the end
// in time slices that keep the GUI live, back, reset and seek through a StepTimeline. A check
// run after every played step can halt the run (the front debugger's "Halt on problem").
// A view reads operation() and lastEvent() when stepped() fires: one signal per frame, however
// many steps the frame took.
class StepController : public QObject {
  Q_OBJECT

 public:
  static constexpr double kMinSpeed = 1.0;     // steps per second
  static constexpr double kMaxSpeed = 5000.0;  // steps per second
  static constexpr int kFrameMs = 16;          // play and run-to slices: about 60 frames/s

  explicit StepController(QObject* parent = nullptr);
  ~StepController() override;

  // Starts a new session on the operations the factory makes (throws what the factory throws).
  void start(StepTimeline::Factory factory, const TimelineOptions& options = {});
  void stop();
  bool active() const { return static_cast<bool>(timeline_); }

  // Valid while active().
  const Operation& operation() const { return timeline_->operation(); }
  Operation& operation() { return timeline_->operation(); }
  const StepEvent& lastEvent() const { return timeline_->lastEvent(); }
  StepTimeline& timeline() { return *timeline_; }
  std::int64_t position() const { return timeline_ ? timeline_->position() : 0; }
  bool done() const { return timeline_ && timeline_->done(); }
  // The total step count once the end was reached or when the operation plans its steps, else
  // the furthest step seen (for sliders).
  std::int64_t knownLength() const;
  bool lengthKnown() const {
    return timeline_ &&
           (timeline_->end().has_value() || timeline_->operation().plannedSteps() >= 0);
  }

  // Called after every step of play, step N and run to k (not when seeking back); false halts.
  void setCheck(StepTimeline::StepCheck check) { check_ = std::move(check); }

  double speed() const { return speed_; }
  bool playing() const { return mode_ == Mode::Playing; }
  bool running() const { return mode_ != Mode::Idle; }
  // Steps taken by the last frame of play or run (for the rate readout).
  std::int64_t lastFrameSteps() const { return lastFrameSteps_; }

 public slots:
  void step();
  void stepMany(int count);
  void play();
  void pause();
  void togglePlay();
  void setSpeed(double stepsPerSecond);
  void runToEnd();
  void runTo(qint64 step);
  void back();
  void reset();
  // Jumps to step k at once (the timeline slider): no checks, only the landing step is recorded.
  void seek(qint64 step);

 signals:
  void started();
  void stopped();
  // The position or the current step changed: redraw.
  void stepped();
  void runningChanged(bool running);
  void finished();
  // A check returned false after this step.
  void halted(qint64 step);

 private:
  enum class Mode { Idle, Playing, Running };
  void setMode(Mode mode);
  void onFrame();
  // Takes up to `count` checked steps; true when the check halted them.
  bool takeSteps(std::int64_t count);
  // Redraw, then stop when halted, at the end or at the run's target.
  void report(std::int64_t before, bool checkHalted);

  std::unique_ptr<StepTimeline> timeline_;
  StepTimeline::StepCheck check_;
  QTimer frameTimer_;
  QElapsedTimer playClock_;
  double speed_ = 10.0;
  double owed_ = 0.0;  // fractional steps carried to the next frame when playing slowly
  Mode mode_ = Mode::Idle;
  std::int64_t target_ = 0;  // Running: the step to stop at
  std::int64_t lastFrameSteps_ = 0;
};

}  // namespace fm::ui
