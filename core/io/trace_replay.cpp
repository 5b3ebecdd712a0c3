#include "core/io/trace_replay.h"

#include <stdexcept>
#include <string>

namespace fm {

TraceReplay::TraceReplay(std::shared_ptr<const StepTrace> trace) : trace_(std::move(trace)) {
  if (!trace_) throw std::invalid_argument("TraceReplay: no trace");
  mesh_.points = trace_->points;
  front_.reserveVertices(mesh_.numPoints());
  for (const auto& [a, b] : trace_->front) {
    if (a < 0 || b < 0 || a >= mesh_.numPoints() || b >= mesh_.numPoints() || a == b) {
      failed_ = true;  // reported by the first step
      continue;
    }
    front_.add(a, b, 0, length2(a, b));
  }
}

double TraceReplay::length2(int a, int b) const {
  return (mesh_.point(b) - mesh_.point(a)).squaredNorm();
}

bool TraceReplay::done() const {
  if (failed_) return errorReplayed_;
  return next_ >= trace_->steps.size() && (!trace_->error || errorReplayed_);
}

double TraceReplay::progress() const {
  const size_t n = trace_->steps.size();
  return n == 0 ? 1.0 : static_cast<double>(next_) / static_cast<double>(n);
}

int TraceReplay::nextBaseEdge() {
  if (next_ >= trace_->steps.size()) return -1;
  const DirectedEdge& base = trace_->steps[next_].base;
  return base.first < 0 || base.first >= mesh_.numPoints() ? -1
                                                           : front_.find(base.first, base.second);
}

OperationError TraceReplay::fail(std::string message, const Vec2& where,
                                 std::vector<int> vertices) {
  failed_ = true;
  errorReplayed_ = true;
  return operationError(OperationError::Kind::TraceMismatch, std::move(message), where,
                        std::move(vertices));
}

StepEvent TraceReplay::step() {
  if (done()) return std::monostate{};
  if (failed_ && next_ == 0 && !errorReplayed_)
    return fail("the trace's starting front names a vertex it does not have", Vec2(0, 0), {});
  if (next_ >= trace_->steps.size()) {
    errorReplayed_ = true;
    failed_ = true;
    return *trace_->error;
  }
  const FrontStep& s = trace_->steps[next_];
  const std::string where = "trace step " + std::to_string(s.step) + ": ";
  const int n = mesh_.numPoints();
  if (s.newVertex) {
    if (s.chosen != n)
      return fail(where + "new vertex {0} where " + std::to_string(n) + " comes next", s.apex,
                  {s.chosen});
    mesh_.addPoint(s.apex);
    front_.reserveVertices(n + 1);
  }
  for (int v : s.triangle)
    if (v < 0 || v >= mesh_.numPoints())
      return fail(where + "the triangle names vertex {0}, which is not there", s.apex, {v});
  for (const auto& [a, b] : s.removed) {
    const int e = a >= 0 && a < mesh_.numPoints() ? front_.find(a, b) : -1;
    if (e < 0)
      return fail(where + "it removes {0}->{1}, which is not on the front", s.apex, {a, b});
    front_.remove(e);
  }
  for (const auto& [a, b] : s.added) {
    if (a < 0 || b < 0 || a >= mesh_.numPoints() || b >= mesh_.numPoints() ||
        front_.find(a, b) >= 0)
      return fail(where + "it adds {0}->{1}, which is already on the front or names no vertex",
                  s.apex, {a, b});
    front_.add(a, b, 0, length2(a, b));
  }
  mesh_.addTriangle(s.triangle[0], s.triangle[1], s.triangle[2]);
  ++next_;
  return s;
}

}  // namespace fm
