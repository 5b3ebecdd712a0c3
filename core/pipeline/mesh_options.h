#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "core/delaunay/delaunay_options.h"
#include "core/front/front_options.h"
#include "core/hybrid/hybrid_options.h"
#include "core/partition/partition_options.h"
#include "core/sizing/size_options.h"

// The one home of the meshing options and their defaults: the CLI, the GUI and the project
// file all read and write this struct. Each algorithm owns its own options; this aggregates them.
namespace fm {

enum class Algorithm { AdvancingFront, DivideAndConquer, ConstrainedDelaunay, Ruppert, Hybrid };

// Every algorithm, in the order to list them (the stress suite meshes with each).
const std::vector<Algorithm>& allAlgorithms();
std::string_view algorithmName(Algorithm a);  // "af", "dc", "cdt", "ruppert", "hybrid"
std::optional<Algorithm> parseAlgorithm(std::string_view name);

struct MeshOptions {
  Algorithm algorithm = Algorithm::AdvancingFront;
  SizeOptions size;
  FrontOptions front;
  PartitionOptions partition;
  DelaunayOptions delaunay;  // ruppert, and af and dc with minAngleGuarantee
  HybridOptions hybrid;      // hybrid, and the front's size with size.hybrid
  // af and dc: after the light cleanup, refine locally (Delaunay refinement of the triangles
  // below delaunay.minAngle or above delaunay.maxArea only) until every triangle meets the bound,
  // input angles below it aside.
  bool minAngleGuarantee = false;
  bool cleanup = true;  // the light smoothing-and-flips pass after af and dc
  // Keep every boundary segment whole; by default af and dc split segments longer than the local
  // size into equal pieces before meshing (discretiseBoundary). cdt and ruppert keep the input's.
  bool keepBoundary = false;
  int threads = 0;  // 0: all hardware threads (divide and conquer)
  // A run expected to make more triangles than this is refused before it starts (it would
  // exhaust memory); 0: no limit. The editor asks, the CLI needs --force.
  double maxTriangles = 50e6;
  // Check the mesher's result with verifyTopology (O(n log n)): a mesh that is not a conforming
  // triangulation of the domain fails the run (WrongMesh) instead of being handed on.
  bool verify = true;
};

}  // namespace fm
