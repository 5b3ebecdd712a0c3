#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace fm {

// What smoothing may do with the vertices on the boundary and on interior constraints.
enum class BoundaryMode {
  Fixed,  // they stay where they are
  Slide,  // a vertex inside a straight run of one segment marker slides along that line
};
std::string_view boundaryModeName(BoundaryMode mode);  // "fixed", "slide"
std::optional<BoundaryMode> parseBoundaryMode(std::string_view name);

// How each vertex of a mesh may move. A vertex is on the boundary when it ends a mesh segment, a
// constrained edge or an edge with one triangle; every other vertex whose triangles close one fan
// around it is free. With BoundaryMode::Slide, a boundary vertex whose two boundary edges carry
// the same marker and are collinear may slide along the line they lie on.
class VertexMobility {
 public:
  enum class Kind : std::uint8_t { Free, Sliding, Fixed };
  // The line a sliding vertex stays on: origin + s * direction, strictly between its two
  // neighbours along the boundary.
  struct SlideLine {
    Vec2 origin;
    Vec2 direction;  // unit length, from `before` towards `after`
    int before = -1;
    int after = -1;
  };

  VertexMobility(const TriMesh& mesh, BoundaryMode mode);  // needs mesh.hasAdjacency()

  Kind kind(int v) const { return kinds_[static_cast<size_t>(v)]; }
  bool movable(int v) const { return kind(v) != Kind::Fixed; }
  const SlideLine& line(int v) const {
    return lines_[static_cast<size_t>(lineIndex_[static_cast<size_t>(v)])];
  }
  // The point of v's line nearest to `target`, kept strictly between its neighbours.
  Vec2 projectOntoLine(int v, const Vec2& target, const std::vector<Vec2>& points) const;
  // `direction` without its component across v's line.
  Vec2 alongLine(int v, const Vec2& direction) const;

 private:
  std::vector<Kind> kinds_;
  std::vector<int> lineIndex_;  // per vertex, -1 unless sliding
  std::vector<SlideLine> lines_;
};

}  // namespace fm
