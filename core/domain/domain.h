#pragma once

#include <vector>

#include "core/geometry/bbox.h"
#include "core/geometry/vec2.h"

namespace fm {

struct DomainVertex {
  Vec2 position;
  double targetSize = 0.0;  // desired element size near this vertex; 0 means "not set"
  int marker = 0;           // boundary marker, as in Triangle's .node files
};

struct Segment {
  int a = -1;  // vertex ids
  int b = -1;
  int marker = 0;
};

// A region point: the face of the segment graph that contains it gets this attribute (written
// to the triangles' tags) and, optionally, a maximum triangle area.
struct Region {
  Vec2 point;
  double attribute = 0.0;
  double maxArea = -1.0;  // < 0 means "no constraint"
};

// The planar straight-line graph to mesh, with Triangle's semantics: the meshed region is every
// bounded face of the segment graph except those that contain a hole point. Segments with the
// meshed region on both sides are interior constraints.
struct Domain {
  std::vector<DomainVertex> vertices;
  std::vector<Segment> segments;
  std::vector<Vec2> holes;
  std::vector<Region> regions;
  // The numbering of the file the domain came from (Triangle files count from 0 or 1): ids shown
  // to a user are id + idBase, so messages match the file.
  int idBase = 0;

  int addVertex(const Vec2& p, double targetSize = 0.0, int marker = 0) {
    vertices.push_back({p, targetSize, marker});
    return static_cast<int>(vertices.size()) - 1;
  }
  int addSegment(int a, int b, int marker = 0) {
    segments.push_back({a, b, marker});
    return static_cast<int>(segments.size()) - 1;
  }
  // Adds a closed loop through the points in order and returns the id of its first vertex.
  int addLoop(const std::vector<Vec2>& points, int marker = 0);

  const Vec2& point(int v) const { return vertices[static_cast<size_t>(v)].position; }
  BBox bounds() const;
  bool empty() const { return vertices.empty(); }
};

}  // namespace fm
