#pragma once

#include <vector>

#include "core/domain/domain.h"
#include "core/domain/domain_issue.h"

namespace fm {

// Everything wrong with a domain, each issue with its ids and point: bad coordinates, indices
// and target sizes, zero-length segments, duplicate vertices, crossing and overlapping segments,
// vertices inside segments, hole and region points on segments; then, if the segments form a
// planar graph, open chains outside the meshed region, holes outside the domain, an empty
// meshed region, and (warnings) isolated vertices and unused region points; and when there is no
// error, the warnings about input that bounds the mesh's quality (inputWarnings).
// O(n log n) on well-spread input: a quadtree finds the candidate pairs.
std::vector<DomainIssue> validate(const Domain& domain);

bool hasErrors(const std::vector<DomainIssue>& issues);

}  // namespace fm
