#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/operation/operation.h"

namespace fm {

struct TimelineOptions {
  // A snapshot is kept every snapshotInterval steps; when more than maxSnapshots are kept, every
  // other one is dropped and the interval doubles. Rewinding replays at most one interval, and
  // the snapshots' memory stays bounded however long the run.
  std::int64_t snapshotInterval = 512;
  int maxSnapshots = 40;
};

// Drives any Operation step by step, forwards and backwards: the step controls' model.
// Going back restores the nearest kept snapshot (Operation::clone) at or before the target and
// replays from there, so scrubbing a long run costs at most one interval of steps; an operation
// that cannot be copied replays from a fresh one made by the factory. Only the step that lands on
// the target is recorded in full, so replays do not pay for records.
class StepTimeline {
 public:
  using Factory = std::function<std::unique_ptr<Operation>()>;
  // Decides after each observed step whether to go on (false halts the run there).
  using StepCheck = std::function<bool(const StepEvent&)>;

  explicit StepTimeline(Factory factory, const TimelineOptions& options = {});

  const Operation& operation() const { return *operation_; }
  Operation& operation() { return *operation_; }
  // Steps taken since the start.
  std::int64_t position() const { return position_; }
  // The full record of the step that led to position() (monostate at the start).
  const StepEvent& lastEvent() const { return lastEvent_; }
  bool done() const { return operation_->done(); }
  // The number of steps of the whole run, once a step has reached its end.
  std::optional<std::int64_t> end() const { return end_; }
  // The furthest step reached so far.
  std::int64_t furthest() const { return furthest_; }

  // One recorded step; returns its event (monostate when already done).
  const StepEvent& forward();
  // Up to `count` steps. With a check, every step is recorded and checked, and a false answer
  // stops there; without one only the last step is recorded. Stops early at the end or on an
  // error event. Returns the number of steps taken.
  std::int64_t advance(std::int64_t count, const StepCheck& check = {});
  // Moves to step k, clamped to [0, end]: forward by stepping, backward from a snapshot.
  void seek(std::int64_t k);
  void reset() { seek(0); }

  int snapshotCount() const { return static_cast<int>(snapshots_.size()); }
  std::int64_t snapshotInterval() const { return interval_; }

 private:
  struct Snapshot {
    std::int64_t position;
    std::unique_ptr<Operation> operation;
  };
  StepEvent takeStep(bool record);
  void keepSnapshot();
  void restore(std::int64_t k);

  Factory factory_;
  TimelineOptions options_;
  std::unique_ptr<Operation> operation_;
  std::vector<Snapshot> snapshots_;  // in increasing position
  std::int64_t interval_;
  std::int64_t position_ = 0;
  std::int64_t furthest_ = 0;
  std::optional<std::int64_t> end_;
  StepEvent lastEvent_;
};

}  // namespace fm
