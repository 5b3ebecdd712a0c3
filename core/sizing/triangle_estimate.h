#pragma once

#include "core/geometry/bbox.h"
#include "core/sizing/size_field.h"

namespace fm {

// About how many triangles a mesher makes over `area` (the meshed region's, inside `bounds`)
// at the field's sizes: the area times the mean of 1 / (sqrt(3)/4 h^2), the mean taken over a
// grid of samples of the bounds. Exact for a uniform field; for a graded one, good to a small
// factor, which is what a limit on a run's size needs.
double estimateTriangles(const SizeField& size, const BBox& bounds, double area);

}  // namespace fm
