#include "core/delaunay/delaunay_options.h"

#include <cmath>

#include "core/domain/domain_topology.h"
#include "core/operation/number_text.h"

namespace fm {

std::vector<DelaunayOptionProblem> delaunayOptionProblems(const DelaunayOptions& options) {
  std::vector<DelaunayOptionProblem> problems;
  if (!(options.minAngle >= 0 && options.minAngle <= kMaxRefinementAngle))
    problems.push_back({"min_angle", "the minimum angle must be between 0 and " +
                                         numberText(kMaxRefinementAngle) +
                                         " degrees (refinement may not end above it), not " +
                                         numberText(options.minAngle)});
  if (!std::isfinite(options.maxArea) || options.maxArea < 0)
    problems.push_back(
        {"max_area", "the maximum area must be a positive number (or 0 for none), not " +
                         numberText(options.maxArea)});
  if (options.steinerBudget < 0)
    problems.push_back({"steiner_budget",
                        "the Steiner point budget must be 0 (automatic) or "
                        "positive, not " +
                            std::to_string(options.steinerBudget)});
  return problems;
}

double areaBoundTriangles(const DomainTopology& topology, double maxArea) {
  double triangles = 0.0;
  for (int f = 1; f < topology.numFaces(); ++f) {
    if (!topology.faceMeshed[static_cast<size_t>(f)]) continue;
    double bound = maxArea;
    const double region = topology.faceMaxArea[static_cast<size_t>(f)];
    if (region > 0 && (bound <= 0 || region < bound)) bound = region;
    if (bound > 0) triangles += topology.faceArea[static_cast<size_t>(f)] / bound;
  }
  return triangles;
}

}  // namespace fm
