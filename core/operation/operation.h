#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <typeinfo>

#include "core/mesh/tri_mesh.h"
#include "core/operation/step_event.h"

namespace fm {

// The one face of every algorithm that changes a mesh, so that the GUI, the CLI and the tests
// drive them all the same way: one unit of work per step().
class Operation {
 public:
  virtual ~Operation() = default;
  virtual StepEvent step() = 0;  // one unit of work; call only while !done()
  virtual bool done() const = 0;
  virtual double progress() const = 0;  // 0..1
  virtual const TriMesh& mesh() const = 0;
  // How often runToEnd checks for cancellation and reports progress, in steps: often enough for
  // an operation whose steps are long.
  virtual std::int64_t stepsPerCheck() const { return 1024; }
  // The number of steps of the whole run when it is known before running it, else -1: a
  // timeline can then offer the whole run at once.
  virtual std::int64_t plannedSteps() const { return -1; }
  // Ask step() to fill the full event records (candidates, removed and added edges...). Batch
  // runs leave it off and do not pay for them; operations without optional records ignore it.
  virtual void setRecording(bool) {}
  // A snapshot: an independent copy in the same state, whose next steps are the same as this
  // one's (steps are deterministic). Null when the operation cannot be copied; a timeline then
  // rewinds by replaying from the start.
  virtual std::unique_ptr<Operation> clone() const { return nullptr; }
  // What the operation offers its viewers beyond the mesh (the front it advances, ...), as the
  // type asked for, or null: use viewOf<View>(operation).
  virtual void* view(const std::type_info&) { return nullptr; }
};

// The operation's view of type View, or null when it has none.
template <class View>
View* viewOf(Operation& operation) {
  return static_cast<View*>(operation.view(typeid(View)));
}

class CancelToken {
 public:
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
};

// Receives progress (0..1) now and then during runToEnd.
using ProgressSink = std::function<void(double)>;
// Receives every event of a run (a trace writer, a viewer).
using StepObserver = std::function<void(const StepEvent&)>;

struct RunOutcome {
  enum class Status { Finished, Cancelled, Failed };
  Status status = Status::Finished;
  std::int64_t steps = 0;
  std::optional<OperationError> error;  // set when Failed
  bool ok() const { return status == Status::Finished; }
};

// Steps the operation until it is done, cancelled or fails. The batch path is the step path.
RunOutcome runToEnd(Operation& operation, const CancelToken& cancel = {},
                    const ProgressSink& progress = {}, const StepObserver& observer = {});

}  // namespace fm
