#include "core/hybrid/hybrid_options.h"

#include <cmath>

#include "core/operation/number_text.h"

namespace fm {

std::string hybridOptionsProblem(const HybridOptions& o) {
  if (!(o.areaFactor > 0) || !std::isfinite(o.areaFactor))
    return "area_factor must be a positive number (got " + numberText(o.areaFactor) + ")";
  if (o.insertionsPerRound < 1 || o.insertionsPerRound > 1000)
    return "insertions_per_round must be in [1, 1000] (got " +
           std::to_string(o.insertionsPerRound) + ")";
  if (o.sweepsPerRound < 1 || o.sweepsPerRound > 1000)
    return "sweeps_per_round must be in [1, 1000] (got " + std::to_string(o.sweepsPerRound) + ")";
  if (!(o.tolerance > 0) || !std::isfinite(o.tolerance))
    return "tolerance must be a positive number (got " + numberText(o.tolerance) + ")";
  if (o.relaxedAfter < 0)
    return "relaxed_after must not be negative (got " + std::to_string(o.relaxedAfter) + ")";
  if (!(o.relaxation > 0 && o.relaxation <= 1))
    return "relaxation must be in (0, 1] (got " + numberText(o.relaxation) + ")";
  if (o.maxRounds < 1 || o.maxRounds > 100000)
    return "max_rounds must be in [1, 100000] (got " + std::to_string(o.maxRounds) + ")";
  return {};
}

}  // namespace fm
