#include "core/operation/operation_error.h"

namespace fm {

namespace {

std::string render(const std::string& form, const std::vector<int>& vertices, int idBase) {
  std::string out;
  out.reserve(form.size() + 8);
  for (size_t i = 0; i < form.size(); ++i) {
    if (form[i] == '{') {
      const size_t close = form.find('}', i);
      if (close != std::string::npos && close > i + 1) {
        size_t index = 0;
        bool digits = true;
        for (size_t k = i + 1; k < close; ++k) {
          digits = digits && form[k] >= '0' && form[k] <= '9';
          index = index * 10 + static_cast<size_t>(form[k] - '0');
        }
        if (digits && index < vertices.size()) {
          const int v = vertices[index];
          out += v < 0 ? std::string("?") : std::to_string(v + idBase);
          i = close;
          continue;
        }
      }
    }
    out += form[i];
  }
  return out;
}

}  // namespace

std::string OperationError::numbered(int idBase) const {
  return form.empty() ? message : render(form, vertices, idBase);
}

const char* operationErrorKindName(OperationError::Kind kind) {
  switch (kind) {
    case OperationError::Kind::InvalidOptions:
      return "invalid_options";
    case OperationError::Kind::InvalidFront:
      return "invalid_front";
    case OperationError::Kind::Stalled:
      return "stalled";
    case OperationError::Kind::NoValidTriangle:
      return "no_valid_triangle";
    case OperationError::Kind::AreaOverrun:
      return "area_overrun";
    case OperationError::Kind::VertexOutside:
      return "vertex_outside";
    case OperationError::Kind::TraceMismatch:
      return "trace_mismatch";
    case OperationError::Kind::TooLarge:
      return "too_large";
    case OperationError::Kind::WrongMesh:
      return "wrong_mesh";
    case OperationError::Kind::NotInserted:
      return "not_inserted";
    case OperationError::Kind::BudgetExhausted:
      return "budget_exhausted";
    case OperationError::Kind::NotConverged:
      return "not_converged";
  }
  return "unknown";
}

OperationError operationError(OperationError::Kind kind, std::string form, const Vec2& where,
                              std::vector<int> vertices) {
  OperationError error;
  error.kind = kind;
  error.where = where;
  error.vertices = std::move(vertices);
  error.message = render(form, error.vertices, 0);
  error.form = std::move(form);
  return error;
}

void renumberVertices(OperationError& error, const std::vector<int>& vertices) {
  error.vertices = vertices;
  if (!error.form.empty()) error.message = render(error.form, error.vertices, 0);
}

}  // namespace fm
