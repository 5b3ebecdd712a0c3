#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fm {

// What Delaunay refinement aims for (Ruppert's algorithm with Shewchuk's refinements).
struct DelaunayOptions {
  // The smallest angle wanted, in degrees; 0 asks for no angle bound. Refinement is known to end
  // up to about 33.8 degrees, so more is refused.
  double minAngle = 20.0;
  // The largest triangle area wanted; <= 0: none. A .poly region's own bound applies in its
  // face, the smaller of the two where both are set.
  double maxArea = 0.0;
  // The most Steiner points a run may add before it stops with an error; 0: automatic (from the
  // input's size and the area bound).
  std::int64_t steinerBudget = 0;
};

inline constexpr double kMaxRefinementAngle = 34.0;

struct DomainTopology;

// The fewest triangles the area bounds allow: each meshed face's area over its bound (maxArea,
// or the face's region bound where smaller); 0 without a bound.
double areaBoundTriangles(const DomainTopology& topology, double maxArea);

// One problem of the options: the field ("min_angle", "max_area", "steiner_budget") and why.
struct DelaunayOptionProblem {
  std::string field;
  std::string message;
};
std::vector<DelaunayOptionProblem> delaunayOptionProblems(const DelaunayOptions& options);

}  // namespace fm
