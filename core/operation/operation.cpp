#include "core/operation/operation.h"

#include <algorithm>

namespace fm {

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::Accepted:
      return "accepted";
    case Verdict::CrossesFront:
      return "crosses_front";
    case Verdict::Inverted:
      return "inverted";
    case Verdict::ContainsNode:
      return "contains_node";
    case Verdict::TooCloseToFront:
      return "too_close_to_front";
    case Verdict::TooCloseToNode:
      return "too_close_to_node";
    case Verdict::LowerScore:
      return "lower_score";
    case Verdict::IsBaseVertex:
      return "is_base_vertex";
    case Verdict::OutsideWall:
      return "outside_wall";
  }
  return "unknown";
}

RunOutcome runToEnd(Operation& operation, const CancelToken& cancel, const ProgressSink& progress,
                    const StepObserver& observer) {
  RunOutcome outcome;
  const std::int64_t checkEvery = std::max<std::int64_t>(1, operation.stepsPerCheck());
  while (!operation.done()) {
    if (outcome.steps % checkEvery == 0) {
      if (cancel.cancelled()) {
        outcome.status = RunOutcome::Status::Cancelled;
        return outcome;
      }
      if (progress) progress(operation.progress());
    }
    StepEvent event = operation.step();
    ++outcome.steps;
    if (observer) observer(event);
    if (auto* error = std::get_if<OperationError>(&event)) {
      outcome.status = RunOutcome::Status::Failed;
      outcome.error = std::move(*error);
      return outcome;
    }
  }
  if (progress) progress(1.0);
  return outcome;
}

}  // namespace fm
