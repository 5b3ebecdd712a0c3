#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace fm {

// Seed 001 §4.4's edge-conforming h-refinement of marked triangles.
enum class RefineMethod {
  // Rivara: every marked triangle is bisected from its longest edge's midpoint; a triangle left
  // with a midpoint on one of its edges is bisected the same way (longest edge first), again
  // until none is left. Each bisected edge along a propagation path is longer than the one
  // before, so it ends; the smallest angle is at least half the input's.
  Rivara,
  // Regular (red-green, Bank): every marked triangle is split into four similar ones by its
  // edges' midpoints (red); a triangle given two or three midpoints is split red too, one given
  // a single midpoint is bisected from it (green). A green pair is glued back into its parent,
  // which is split red, before a later refinement splits either of its halves, so that every
  // triangle stays similar to one of the input or to the bisection of one: the smallest angle
  // never falls below half the input's, however often it runs.
  RedGreen,
};
std::string_view refineMethodName(RefineMethod m);  // "rivara", "red-green"
std::optional<RefineMethod> parseRefineMethod(std::string_view name);

struct RefineReport {
  int marked = 0;           // triangles marked
  int split = 0;            // triangles split (marked, and those the conformity asked for)
  int addedVertices = 0;    // midpoints made
  int glued = 0;            // red-green: green pairs glued back before splitting
  int trianglesBefore = 0;  // of the mesh
  int trianglesAfter = 0;
};

// Refines a conforming mesh, keeping what it has learnt between runs (the midpoints made and
// the green pairs), so that repeated red-green refinement glues its green pairs back. Vertex ids
// of the mesh are kept; midpoints follow. A triangle's children take its tag; a segment split
// at a midpoint becomes two with its marker. The mesh must have its adjacency or none.
class MeshRefiner {
 public:
  explicit MeshRefiner(TriMesh mesh);

  // marked: one flag per triangle of mesh() (non-zero: refine). Throws std::invalid_argument
  // when the size does not match.
  RefineReport refine(const std::vector<char>& marked, RefineMethod method);

  const TriMesh& mesh() const { return mesh_; }
  TriMesh takeMesh();

 private:
  struct Green {
    Triangle parent;  // (a, b, c) counter-clockwise, the midpoint on a-b
    int midpoint;
  };
  static std::array<int, 3> sortedKey(const Triangle& t);

  int midpoint(int a, int b);                // the midpoint of a-b, made on first asking
  int existingMidpoint(int a, int b) const;  // or -1
  int longestEdge(const Triangle& t) const;  // index of the edge opposite that corner
  int splitEdges(const Triangle& t) const;   // how many of its edges have a midpoint
  void bisect(size_t t, std::vector<Triangle>& out, std::vector<int>& outTags);
  void rivara(std::vector<char>& marked, RefineReport& report);
  void redGreen(std::vector<char>& marked, RefineReport& report);
  void finish();

  TriMesh mesh_;
  std::vector<Segment> baseSegments_;  // the segments before any split
  std::unordered_map<std::uint64_t, int> midpoints_;
  std::map<std::array<int, 3>, Green> green_;  // by a green child's sorted corners
};

}  // namespace fm
