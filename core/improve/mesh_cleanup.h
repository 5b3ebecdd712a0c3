#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/improve/edge_flipping.h"
#include "core/improve/improve_operation.h"

namespace fm {

struct CleanupOptions {
  bool collapseTinyEdges = true;
  // An edge is tiny when it is shorter than this fraction of the mean length of the edges
  // around the vertex it would remove.
  double tinyEdgeRatio = 0.25;
  bool removeValence3 = true;
  bool balanceValence = true;
};

// Local topological corrections (seed 000, slide 12), one per step, in three phases:
// 1. collapse tiny edges: a free vertex merges into its neighbour across its shortest edge
//    (into the midpoint when both are free), only if the link condition holds, nothing inverts
//    and the worst radius ratio around the edge does not drop;
// 2. remove free vertices of valence 3, replacing their three triangles by one;
// 3. balance valences by flips (EdgeFlipping with FlipCriterion::Valence).
// Phases 1 and 2 repeat their sweep over the vertices until one makes no change. Only free
// vertices (on no segment, constrained edge or boundary edge) are ever removed, so segments and
// constrained edges stay as they are. Ids stay dense (see LocalEdit).
//
// It owns the mesh it cleans (the valence balancing borrows it for its phase); a clone is a copy
// in the same state.
class MeshCleanup : public ImproveOperation {
 public:
  explicit MeshCleanup(TriMesh mesh, const CleanupOptions& options = {});

  StepEvent step() override;  // a LocalEdit or an EdgeFlip; nothing when a phase ends
  bool done() const override { return phase_ == Phase::Done; }
  double progress() const override;
  const TriMesh& mesh() const override { return balancing_ ? balancing_->mesh() : mesh_; }
  void setRecording(bool on) override { recording_ = on; }
  std::unique_ptr<Operation> clone() const override { return std::make_unique<MeshCleanup>(*this); }
  const ImproveCounts& counts() const override { return counts_; }
  TriMesh releaseMesh() override;

 private:
  enum class Phase { Collapse, Valence3, Balance, Done };

  StepEvent stepPhase();
  double phaseProgress() const;
  void nextPhase();
  bool collapseShortestEdge(int v, LocalEdit& edit);
  bool removeIfValence3(int v, LocalEdit& edit);
  void collectStar(int v, std::vector<int>& triangles) const;
  void collectNeighbours(int v, const std::vector<int>& star, std::vector<int>& neighbours) const;
  void joinAcross(int t, int u, int p, int q, bool constrained);
  std::pair<int, int> removeTriangle(int t);
  int removeVertex(int v);
  // LocalEdit::changedTriangles from the triangles kept by the edit, as ids before it.
  std::vector<int> changedTriangles(std::vector<int> kept, const LocalEdit& edit) const;

  TriMesh mesh_;  // empty while balancing_ has it
  CleanupOptions options_;
  Phase phase_ = Phase::Collapse;
  int cursor_ = 0;
  bool changedThisSweep_ = false;
  bool recording_ = false;
  double progress_ = 0.0;
  std::vector<int> vertexTriangle_;               // one triangle around each vertex, -1 if none
  std::vector<std::uint8_t> free_;                // per vertex
  std::vector<std::vector<int>> vertexSegments_;  // segment ids at each vertex
  std::optional<EdgeFlipping> balancing_;
  std::int64_t flipsBeforeBalancing_ = 0;
  ImproveCounts counts_;
  // Reused by every step, so a batch run does not allocate per step.
  std::vector<int> starA_, starB_, ringA_, ringB_;
};

}  // namespace fm
