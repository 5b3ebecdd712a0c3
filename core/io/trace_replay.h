#pragma once

#include <memory>

#include "core/front/front.h"
#include "core/front/front_view.h"
#include "core/io/step_trace.h"
#include "core/mesh/tri_mesh.h"
#include "core/operation/operation.h"

namespace fm {

// Replays a recorded advancing-front trace (the CLI's mesh --trace) as an operation: each step
// adds the recorded apex and triangle and applies the recorded front changes, checking them
// against the front it keeps, and returns the recorded step. A trace that contradicts itself
// (an edge removed that is not on the front, a vertex id out of order) ends in an error event
// that names the step; a trace that ended in an error replays that error last.
class TraceReplay final : public Operation, public FrontView {
 public:
  explicit TraceReplay(std::shared_ptr<const StepTrace> trace);

  StepEvent step() override;
  bool done() const override;
  double progress() const override;
  const TriMesh& mesh() const override { return mesh_; }
  std::unique_ptr<Operation> clone() const override { return std::make_unique<TraceReplay>(*this); }

  const Front& front() const override { return front_; }
  const StepTrace& trace() const { return *trace_; }
  // The front edge the next step builds on, or -1.
  int nextBaseEdge() override;
  void* view(const std::type_info& type) override {
    return type == typeid(FrontView) ? static_cast<FrontView*>(this) : nullptr;
  }

 private:
  OperationError fail(std::string message, const Vec2& where, std::vector<int> vertices);
  double length2(int a, int b) const;

  std::shared_ptr<const StepTrace> trace_;
  TriMesh mesh_;
  Front front_;
  size_t next_ = 0;
  bool failed_ = false;
  bool errorReplayed_ = false;
};

}  // namespace fm
