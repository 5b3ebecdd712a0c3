#pragma once

#include <optional>
#include <string_view>

#include "core/delaunay/delaunay_options.h"
#include "core/front/front_options.h"
#include "core/partition/partition_options.h"
#include "core/sizing/size_options.h"

// The one home of the meshing options and their defaults: the CLI, the GUI and the project
// file all read and write this struct. Each algorithm owns its own options; this aggregates them.
namespace fm {

enum class Algorithm { AdvancingFront, DivideAndConquer, ConstrainedDelaunay, Ruppert };

std::string_view algorithmName(Algorithm a);  // "af", "dc", "cdt", "ruppert"
std::optional<Algorithm> parseAlgorithm(std::string_view name);

struct MeshOptions {
  Algorithm algorithm = Algorithm::AdvancingFront;
  SizeOptions size;
  FrontOptions front;
  PartitionOptions partition;
  DelaunayOptions delaunay;  // ruppert, and af and dc with minAngleGuarantee
  // af and dc: after the light cleanup, refine locally (Delaunay refinement of the triangles
  // below delaunay.minAngle or above delaunay.maxArea only) until every triangle meets the bound,
  // input angles below it aside.
  bool minAngleGuarantee = false;
  bool cleanup = true;  // the light smoothing-and-flips pass after af and dc
  // Keep every boundary segment whole; by default af and dc split segments longer than the local
  // size into equal pieces before meshing (discretiseBoundary). cdt and ruppert keep the input's.
  bool keepBoundary = false;
  int threads = 0;  // 0: all hardware threads (divide and conquer)
};

}  // namespace fm
