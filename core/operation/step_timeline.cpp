#include "core/operation/step_timeline.h"

#include <algorithm>
#include <stdexcept>

namespace fm {

StepTimeline::StepTimeline(Factory factory, const TimelineOptions& options)
    : factory_(std::move(factory)),
      options_(options),
      interval_(std::max<std::int64_t>(1, options.snapshotInterval)) {
  operation_ = factory_();
  if (!operation_) throw std::invalid_argument("StepTimeline: the factory made no operation");
  operation_->setRecording(false);
  keepSnapshot();
  if (operation_->done()) end_ = 0;
}

StepEvent StepTimeline::takeStep(bool record) {
  if (position_ % interval_ == 0) keepSnapshot();
  operation_->setRecording(record);
  StepEvent event = operation_->step();
  ++position_;
  furthest_ = std::max(furthest_, position_);
  if (operation_->done()) end_ = position_;
  return event;
}

void StepTimeline::keepSnapshot() {
  if (!snapshots_.empty() && snapshots_.back().position >= position_) return;
  std::unique_ptr<Operation> copy = operation_->clone();
  if (!copy) return;  // rewinding replays from the factory instead
  snapshots_.push_back({position_, std::move(copy)});
  if (static_cast<int>(snapshots_.size()) <= options_.maxSnapshots) return;
  interval_ *= 2;
  std::erase_if(snapshots_, [this](const Snapshot& s) { return s.position % interval_ != 0; });
}

const StepEvent& StepTimeline::forward() {
  if (operation_->done()) {
    lastEvent_ = std::monostate{};
    return lastEvent_;
  }
  lastEvent_ = takeStep(true);
  return lastEvent_;
}

std::int64_t StepTimeline::advance(std::int64_t count, const StepCheck& check) {
  std::int64_t taken = 0;
  while (taken < count && !operation_->done()) {
    const bool last = taken + 1 == count;
    StepEvent event = takeStep(last || static_cast<bool>(check));
    ++taken;
    const bool failed = std::holds_alternative<OperationError>(event);
    const bool halt = check && !check(event);
    if (last || failed || halt || operation_->done() || check) lastEvent_ = std::move(event);
    if (failed || halt) break;
  }
  return taken;
}

void StepTimeline::restore(std::int64_t k) {
  // The step that lands on k is replayed too (its record is the one shown), so the snapshot
  // must lie before k; only k = 0 starts on one.
  const std::int64_t latest = k > 0 ? k - 1 : 0;
  auto it = std::upper_bound(snapshots_.begin(), snapshots_.end(), latest,
                             [](std::int64_t p, const Snapshot& s) { return p < s.position; });
  if (it != snapshots_.begin()) {
    const Snapshot& s = *std::prev(it);
    operation_ = s.operation->clone();
    position_ = s.position;
  } else {
    operation_ = factory_();
    position_ = 0;
  }
  lastEvent_ = std::monostate{};
}

void StepTimeline::seek(std::int64_t k) {
  k = std::max<std::int64_t>(0, k);
  if (end_) k = std::min(k, *end_);
  if (k == position_) return;
  if (k < position_) restore(k);
  if (k > position_) advance(k - position_);
}

}  // namespace fm
