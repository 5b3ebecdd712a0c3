#include "core/front/front_options.h"

namespace fm {

std::string frontOptionsProblem(const FrontOptions& o) {
  auto number = [](double v) { return std::to_string(v); };
  if (!(o.minApexRatio > 0.5))
    return "min_apex_ratio must exceed 0.5 (got " + number(o.minApexRatio) + ")";
  if (!(o.maxApexRatio >= o.minApexRatio) || !(o.maxApexRatio < 1e6))
    return "max_apex_ratio must be at least min_apex_ratio (got " + number(o.maxApexRatio) + ")";
  if (!(o.nodeProximity >= 0) || !(o.edgeProximity >= 0))
    return "node_proximity and edge_proximity must not be negative";
  if (!(o.ballRadius > o.nodeProximity) || !(o.ballRadius > o.edgeProximity) ||
      !(o.ballRadius < 1e6))
    return "ball_radius must exceed node_proximity and edge_proximity (got " +
           number(o.ballRadius) + ")";
  if (o.maxBallDoublings < 0 || o.maxBallDoublings > 40)
    return "max_ball_doublings must be in [0, 40] (got " + std::to_string(o.maxBallDoublings) + ")";
  if (!(o.existingNodeBonus > 0) || !(o.existingNodeBonus < 1e6))
    return "existing_node_bonus must be positive (got " + number(o.existingNodeBonus) + ")";
  return {};
}

}  // namespace fm
