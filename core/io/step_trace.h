#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/operation/step_event.h"

// Advancing-front step traces: JSON lines (README "Step traces"). The first line is a header with
// the starting points and front; then one line per step, and an error line if the run failed.
namespace fm {

struct StepTrace {
  std::vector<Vec2> points;         // the mesh's points before the first step
  std::vector<DirectedEdge> front;  // the starting front
  std::vector<FrontStep> steps;
  std::optional<OperationError> error;  // the run's last event, if it failed
};

// Writes a trace as the run goes: the header first, then each event as it comes.
class StepTraceWriter {
 public:
  explicit StepTraceWriter(std::ostream& out) : out_(out) {}
  void writeHeader(const std::vector<Vec2>& points, const std::vector<DirectedEdge>& front);
  // FrontStep and OperationError become lines; other events are not part of an AF trace.
  void write(const StepEvent& event);

 private:
  std::ostream& out_;
};

// One step as its JSON line (without the newline).
std::string frontStepLine(const FrontStep& step);

// Reads a trace; throws FormatError (file, line, problem) on anything malformed.
StepTrace readStepTrace(const std::string& path);

std::optional<Verdict> parseVerdict(std::string_view name);

}  // namespace fm
