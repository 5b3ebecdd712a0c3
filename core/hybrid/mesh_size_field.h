#pragma once

#include <vector>

#include "core/geometry/bbox.h"
#include "core/mesh/tri_mesh.h"
#include "core/sizing/size_field.h"

namespace fm {

// A size field given at the vertices of a triangle mesh, linear in each triangle: the hybrid's
// converged element-size function (seed 002) as the front's size (`--size hybrid`). A lookup
// finds the triangle through a uniform grid of buckets (each lists the triangles whose box meets
// it); a point in no triangle (a hole, just outside the boundary) takes the value of the nearest
// point of the nearest triangle listed around it.
class MeshSizeField final : public SizeField {
 public:
  // sizes: one positive value per mesh vertex.
  MeshSizeField(const TriMesh& mesh, const std::vector<double>& sizes);

  double size(const Vec2& p) const override;
  double minSize(const BBox& box) const override;
  double maxSize() const override { return max_; }

 private:
  int cellX(double x) const;
  int cellY(double y) const;
  // The value of triangle t at p clamped into it, and the squared distance from p to it.
  double valueAt(int t, const Vec2& p, double& distance2) const;

  std::vector<Vec2> points_;
  std::vector<Triangle> triangles_;
  std::vector<double> sizes_;
  BBox box_;
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<int> offsets_;  // per cell + 1: into entries_
  std::vector<int> entries_;  // triangle ids
  std::vector<double> cellMin_;
  double min_ = 0.0, max_ = 0.0;
};

}  // namespace fm
