#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/geometry/bbox.h"
#include "core/geometry/vec2.h"

namespace fm {

// An incremental constrained Delaunay triangulation (seeds 001 and 004): Bowyer-Watson insertion
// with a walking point location, constrained edges recovered by retriangulating the cavity they
// cross, and Steiner points on constrained edges. Every topological decision goes through the
// exact predicates (orient2d, incircle).
//
// It lives inside a big enclosing triangle whose corners are the vertices 0, 1, 2 (kSuper), so
// the points added by the caller are numbered from kFirstVertex. Its triangles are not those of
// the points' convex hull; the constrained edges that bound a domain hide the enclosing corners
// from every triangle inside them, so what a domain keeps is its constrained Delaunay
// triangulation.
//
// Conventions as TriMesh's: triangles counter-clockwise, edge i opposite corner i, neighbour i
// across edge i. A constrained edge carries a label (a domain segment id, >= 0) on both sides.
class DelaunayTriangulation {
 public:
  static constexpr int kNone = -1;
  static constexpr int kFirstVertex = 3;

  // bounds: the box every point added later lies in (a wider one does no harm).
  explicit DelaunayTriangulation(const BBox& bounds);

  int numVertices() const { return static_cast<int>(points_.size()); }
  int numSlots() const { return static_cast<int>(corners_.size()); }  // triangle slots
  int numTriangles() const { return numSlots() - static_cast<int>(freeSlots_.size()); }
  const Vec2& point(int v) const { return points_[static_cast<size_t>(v)]; }
  const std::vector<Vec2>& points() const { return points_; }

  bool alive(int t) const { return corners_[static_cast<size_t>(t)][0] >= 0; }
  const std::array<int, 3>& corners(int t) const { return corners_[static_cast<size_t>(t)]; }
  int neighbour(int t, int edge) const { return neighbours_[static_cast<size_t>(t)][edge]; }
  int label(int t, int edge) const { return labels_[static_cast<size_t>(t)][edge]; }
  bool constrained(int t, int edge) const { return label(t, edge) >= 0; }
  bool touchesSuper(int t) const {
    const auto& c = corners(t);
    return c[0] < kFirstVertex || c[1] < kFirstVertex || c[2] < kFirstVertex;
  }
  // A triangle that has v as a corner (kNone for an unused vertex).
  int triangleOf(int v) const { return vertexTriangle_[static_cast<size_t>(v)]; }

  // What the last insertion or recovery changed: the slots it freed or filled, and the
  // corners of the triangles it removed (in the order found).
  struct Change {
    std::vector<int> removedSlots;
    std::vector<std::array<int, 3>> removed;
    std::vector<int> added;  // slots of the new triangles
  };
  const Change& lastChange() const { return change_; }
  void setRecording(bool on) { recording_ = on; }

  // The triangle that contains p (inside or on its border), walking from `start` (any live
  // triangle; kNone: the last one made). Stochastic visibility walk: it ends on any
  // triangulation.
  int locate(const Vec2& p, int start = kNone) const;

  struct Insertion {
    int vertex = kNone;         // the new vertex, or the existing one at p
    bool existing = false;      // p was already a vertex
    bool onConstraint = false;  // p lay on a constrained edge, which was split in two
  };
  // Inserts p (Bowyer-Watson). A point equal to a vertex is not added; a point on a constrained
  // edge splits it, both halves keeping its label.
  Insertion insert(const Vec2& p, int start = kNone);

  // Adds a vertex that is not in the triangulation yet (so that the caller's numbering holds
  // whatever the insertion order), and inserts such a vertex later, as insert() does; a vertex
  // equal to an inserted one stays out and the insertion names that one.
  int addPoint(const Vec2& p);
  Insertion insertVertex(int v, int start = kNone);
  bool inserted(int v) const { return triangleOf(v) != kNone; }
  // Moves a vertex without changing the connectivity (the caller keeps its triangles valid).
  void movePoint(int v, const Vec2& p) { points_[static_cast<size_t>(v)] = p; }

  // Inserts p as the split point of the constrained edge (a, b): both pieces keep the edge's
  // label. p should lie on the edge up to rounding. Returns kNone, changing nothing, when the
  // edge does not exist or p would make an inverted triangle.
  int splitConstrainedEdge(int a, int b, const Vec2& p);

  // Bowyer-Watson cavity of p grown from triangle t across unconstrained edges, without
  // changing anything: the triangles whose circumcircle holds p strictly. Fills the cavity's
  // constrained boundary edges (as corner pairs with the cavity on their left) and tells
  // whether p lies in the cavity (so that inserting it there is valid).
  struct Cavity {
    std::vector<int> triangles;
    std::vector<std::array<int, 2>> constrainedBoundary;
    bool containsPoint = false;
  };
  void findCavity(const Vec2& p, int t, Cavity& cavity);
  // Inserts p into a cavity findCavity() returned with containsPoint; returns the new vertex,
  // or kNone when p would make an inverted triangle (nothing changes then).
  int insertInCavity(const Vec2& p, const Cavity& cavity);

  // Makes (a, b) a chain of constrained edges labelled `label`: the edges it crosses are removed
  // and the cavity on each side retriangulated (constrained Delaunay); a vertex exactly on ab
  // splits it there. False when ab crosses another constrained edge (nothing past that point
  // changes then).
  bool insertConstraint(int a, int b, int label);

  // The triangle with edge a -> b (corner order), and the edge's index in it; {kNone, -1}.
  std::pair<int, int> findEdge(int a, int b) const;

  // A number each triangle carries for its owner (a region); new triangles take the number of
  // the removed triangle on whose outer edge they stand. -1 at first.
  int tag(int t) const { return tags_[static_cast<size_t>(t)]; }
  void setTag(int t, int value) { tags_[static_cast<size_t>(t)] = value; }

 private:
  int newSlot();
  void setTriangle(int t, int a, int b, int c);
  void link(int t, int edge, int other, int otherEdge);
  int edgeIndexTowards(int t, int other) const;
  int splitEdgeAt(int a, int b, int v);
  bool insertSegmentPiece(int a, int b, int label, int& reached);
  void growCavity(const Vec2& p, const int* seeds, int seedCount, bool grow, Cavity& cavity);
  int fillCavity(int v, const std::vector<int>& cavity, int edgeA, int edgeB, int edgeLabel);
  void triangulatePseudoPolygon(int p, int q, const std::vector<int>& chain, size_t begin,
                                size_t end, std::vector<std::array<int, 3>>& out) const;

  std::vector<Vec2> points_;
  std::vector<int> vertexTriangle_;
  std::vector<std::array<int, 3>> corners_;
  std::vector<std::array<int, 3>> neighbours_;
  std::vector<std::array<int, 3>> labels_;
  std::vector<int> tags_;
  std::vector<int> freeSlots_;
  mutable int lastTriangle_ = 0;
  mutable std::uint64_t walkState_ = 0x2545f4914f6cdd1dull;

  // Scratch, reused between calls.
  std::vector<std::uint32_t> mark_;
  std::uint32_t epoch_ = 0;
  Cavity cavity_;
  struct BoundaryEdge {
    int a, b;     // corners, the cavity on the left
    int outside;  // the triangle across, or kNone
    int outsideEdge;
    int label;
    int tag;  // of the cavity triangle on its left
  };
  std::vector<BoundaryEdge> boundary_;
  std::vector<int> stack_;
  std::vector<int> vertexScratch_;  // per vertex: a new triangle's index in the fan
  std::unordered_map<std::uint64_t, std::pair<int, int>> halfEdges_;
  Change change_;
  bool recording_ = false;
};

}  // namespace fm
