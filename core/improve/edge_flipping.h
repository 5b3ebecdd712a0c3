#pragma once

#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "core/improve/edge_flip.h"
#include "core/improve/improve_operation.h"
#include "core/improve/improve_report.h"

namespace fm {

enum class FlipCriterion {
  Delaunay,     // Lawson: flip while the opposite apex is strictly inside the circumcircle (exact)
  MaxMinAngle,  // flip when it raises the smaller minimum angle of the two triangles
  MinMaxAngle,  // flip when it lowers the larger maximum angle of the two triangles
  Valence,      // flip when it brings the four corners' valences closer to the ideal
};
std::string_view flipCriterionName(FlipCriterion c);  // "delaunay", "maxmin", "minmax", "valence"
std::optional<FlipCriterion> parseFlipCriterion(std::string_view name);

struct FlipOptions {
  FlipCriterion criterion = FlipCriterion::Delaunay;
  // Valence: a flip may lower the worse radius ratio of the two triangles to this fraction of
  // the old one, no further.
  double valenceQualityFactor = 0.8;
  // When > 0, the loop starts from the edges of the triangles whose radius ratio is below it
  // instead of from every edge (flips still push their quads' outer edges): the work follows
  // the number of poor triangles, not the size of the mesh.
  double focusBelow = 0.0;
};

// Lawson's flip loop: a stack of edges to test, every interior unconstrained edge at the start
// (or those of the poor triangles, FlipOptions::focusBelow);
// each flip pushes the four outer edges of its quad. One flip per step. Every criterion
// strictly improves a bounded measure, so the loop ends; constrained edges never flip.
//
// Valence: an interior vertex's ideal valence is 6; a boundary vertex's is the number of
// 60-degree triangles its interior angle holds, plus one.
//
// It owns the mesh it flips; a clone copies it with the stack (the ideal valences, which never
// change, are shared).
class EdgeFlipping : public ImproveOperation {
 public:
  explicit EdgeFlipping(TriMesh mesh, const FlipOptions& options = {});

  StepEvent step() override;  // an EdgeFlip, or nothing when the last edges needed no flip
  bool done() const override { return pending_.empty(); }
  double progress() const override;
  const TriMesh& mesh() const override { return mesh_; }
  std::unique_ptr<Operation> clone() const override {
    return std::make_unique<EdgeFlipping>(*this);
  }

  const ImproveCounts& counts() const override { return counts_; }
  TriMesh releaseMesh() override { return std::exchange(mesh_, {}); }

 private:
  bool wantsFlip(const EdgeQuad& quad) const;
  void push(int t, int edge);
  void updateProgress();

  TriMesh mesh_;
  FlipOptions options_;
  std::vector<int> pending_;  // 3 * triangle + edge, tested from the back
  std::int64_t tested_ = 0;
  double progress_ = 0.0;
  ImproveCounts counts_;
  std::vector<int> valence_;                              // Valence only
  std::shared_ptr<const std::vector<int>> idealValence_;  // Valence only
};

// True when edge `edge` of t is locally Delaunay: boundary, constrained, or its opposite apex
// is not strictly inside the circumcircle (exact incircle).
bool isLocallyDelaunay(const TriMesh& mesh, int t, int edge);

}  // namespace fm
