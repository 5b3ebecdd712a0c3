#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/bbox.h"
#include "core/mesh/tri_mesh.h"

namespace fm {

// Which triangles to refine: one flag per triangle.
std::vector<char> marksBelowQuality(const TriMesh& mesh, double radiusRatio);  // rho < T
std::vector<char> marksBelowAngle(const TriMesh& mesh, double degrees);        // min angle < D
std::vector<char> marksInBox(const TriMesh& mesh, const BBox& box);  // centroid in the box
// Throws std::invalid_argument naming the first id that is no triangle of the mesh.
std::vector<char> marksOfTriangles(const TriMesh& mesh, const std::vector<int>& ids);

// A marking rule as the command line writes it: "quality<T" (radius ratio below T),
// "angle<D" (smallest angle below D degrees), "box:x0,y0,x1,y1" (centroid inside),
// "ids:i,j,k" (triangle ids, from 0).
struct MarkRule {
  enum class Kind { Quality, Angle, Box, Ids };
  Kind kind = Kind::Quality;
  double threshold = 0.0;
  BBox box;
  std::vector<int> ids;
};
// Throws std::invalid_argument saying what is wrong with the text.
MarkRule parseMarkRule(std::string_view text);
std::vector<char> applyMarkRule(const TriMesh& mesh, const MarkRule& rule);

}  // namespace fm
