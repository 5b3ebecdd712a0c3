#pragma once

#include <memory>

#include "core/domain/domain.h"
#include "core/domain/domain_topology.h"
#include "core/sizing/size_field.h"
#include "core/sizing/size_options.h"

namespace fm {

// The size field meshDomain uses for a domain.
// - Automatic (the default): each boundary node's size is the mean length of its segments that
//   border the meshed region (seed 002), spread inside by the Laplace-smoothed background field.
// - Uniform h: every boundary node gets h (a uniform field when nothing else is set).
// In both, a vertex's targetSize (boundary or isolated) replaces its size, and point sources
// lower the field around them. Requires h > 0 when not automatic.
std::shared_ptr<const SizeField> makeSizeField(const Domain& domain, const DomainTopology& topology,
                                               const SizeOptions& options);

}  // namespace fm
