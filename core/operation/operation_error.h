#pragma once

#include <string>
#include <vector>

#include "core/geometry/vec2.h"

namespace fm {

// The operation cannot go on; step() will not be called again. Carries what went wrong (a kind
// to test and branch on), where, and the vertices involved.
struct OperationError {
  enum class Kind {
    InvalidOptions,   // an option the operation cannot run with
    InvalidFront,     // the starting front names no vertex, repeats an edge or is not closed
    Stalled,          // the step limit was reached before the front closed
    NoValidTriangle,  // a front edge has no valid apex: the front is broken
    AreaOverrun,      // the mesh covers more area than the front enclosed
    VertexOutside,    // an isolated vertex lies outside the region
    TraceMismatch,    // a replayed trace does not fit the front it replays on
    TooLarge,         // the run would make more triangles than the limit (MeshOptions)
    WrongMesh,        // the mesh made is not a conforming triangulation (verifyTopology)
    NotInserted,      // constrained Delaunay: a vertex, a segment or a split could not be made
    BudgetExhausted,  // refinement used its Steiner-point budget before meeting its bounds
    NotConverged,     // an iteration (the hybrid's rounds) reached its limit unsettled
  };
  Kind kind = Kind::InvalidOptions;
  std::string message;  // one sentence; vertex ids are the mesh's, counted from 0
  Vec2 where{0, 0};
  std::vector<int> vertices;
  // The message with "{i}" for the id of vertices[i] (empty: the message names no vertex), so
  // that numbered() can count them as the input file does.
  std::string form;

  // The message with vertex ids counted from idBase (1 for a 1-based .poly), as check does.
  std::string numbered(int idBase) const;
};

const char* operationErrorKindName(OperationError::Kind kind);  // "invalid_front", ...

// An error whose message is `form` with "{i}" replaced by vertices[i].
OperationError operationError(OperationError::Kind kind, std::string form, const Vec2& where,
                              std::vector<int> vertices = {});

// Renumbers the vertices (a mesher that ran on local ids) and renders the message again.
void renumberVertices(OperationError& error, const std::vector<int>& vertices);

}  // namespace fm
