#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/delaunay/delaunay_mesher.h"
#include "core/domain/domain.h"
#include "core/domain/domain_topology.h"
#include "core/hybrid/hybrid_options.h"
#include "core/improve/edge_flipping.h"
#include "core/mesh/tri_mesh.h"
#include "core/operation/operation.h"

namespace fm {

struct HybridReport {
  int rounds = 0;                  // rounds finished
  bool converged = false;          // the last round met the tolerance
  std::int64_t centroids = 0;      // nodes inserted
  std::int64_t flips = 0;          // Delaunay flips of the reconnections
  std::int64_t rejectedMoves = 0;  // smoothing moves refused (they would fold a triangle)
  double lastMove = 0.0;           // the last sweep's largest move, relative to the node's size
  double lastSizeChange = 0.0;     // the last sweep's largest relative size change
};

// Seed 002's Advancing-front/Delaunay hybrid in two dimensions: the boundary nodes get the mean
// length of their segments as their size; the boundary nodes are triangulated constrained
// Delaunay (DelaunayMesher, Triangulate); then, round after round, the centroid of every triangle
// larger than its size allows is inserted (twice per round), the new node's size weighted from
// its corners by inverse distance; the node positions and the size field are Laplace-smoothed
// (boundary nodes fixed, the boundary's sizes as Dirichlet data, so the sizes tend to a discrete
// harmonic function convected with the nodes); and the nodes are reconnected by Lawson's
// Delaunay flips with the domain's segments blocked. It stops when a round inserts nothing and
// the smoothing has settled, or fails (NotConverged) after maxRounds.
//
// Steps: the constrained Delaunay steps (one input vertex, one segment, the carving), then one
// centroid per step (an InsertionStep, reason TooLarge), one Laplace sweep per step (the sweep's
// largest move as a VertexMove), one flip per step (EdgeFlip). Mesh vertices 0..n-1 are the
// domain's; the triangles' tags are the regions' attributes.
class HybridMesher : public Operation {
 public:
  // The run's phases in order; a round is Insert, Smooth, Reconnect.
  enum class Phase { Triangulate, Insert, Smooth, Reconnect, Done };

  HybridMesher(std::shared_ptr<const Domain> domain, std::shared_ptr<const DomainTopology> topology,
               const HybridOptions& options = {});
  HybridMesher(const HybridMesher& other);
  HybridMesher& operator=(const HybridMesher&) = delete;

  StepEvent step() override;
  bool done() const override { return phase_ == Phase::Done; }
  double progress() const override;
  const TriMesh& mesh() const override;
  void setRecording(bool on) override;
  std::unique_ptr<Operation> clone() const override {
    return std::make_unique<HybridMesher>(*this);
  }

  // The size at each mesh vertex (the element size field of seed 002); after the run, the
  // converged field.
  const std::vector<double>& sizes() const { return sizes_; }
  const HybridReport& report() const { return report_; }
  // The round under way (1-based; 0 while the boundary is triangulated).
  int round() const { return round_; }
  // The phase the last step() was in (Triangulate before the first), and the one the next is.
  Phase lastStepPhase() const { return lastStepPhase_; }
  Phase phase() const { return phase_; }
  // The sweep of the round the last Smooth step made (1-based).
  int sweep() const { return sweep_; }

 private:
  StepEvent triangulateStep();
  StepEvent insertStep();
  StepEvent smoothStep();
  StepEvent reconnectStep();
  void startMeshing();
  void startRound();
  bool collectTooLarge();  // the triangles too large now; false when none
  bool tooLarge(int t) const;
  void endRound(StepEvent& event);

  std::shared_ptr<const Domain> domain_;
  std::shared_ptr<const DomainTopology> topology_;
  HybridOptions options_;
  bool recording_ = false;

  std::unique_ptr<DelaunayMesher> cdt_;
  std::optional<EdgeFlipping> flipper_;
  TriMesh mesh_;
  std::vector<double> sizes_;
  std::vector<char> pinned_;     // per vertex: on a segment or a domain vertex (never moves)
  std::vector<char> dirichlet_;  // per vertex: its size is boundary data (on a segment)
  Phase phase_ = Phase::Triangulate;
  Phase lastStepPhase_ = Phase::Triangulate;
  int round_ = 0;
  int pass_ = 0;  // centroid pass within the round
  int sweep_ = 0;
  std::vector<int> pending_;  // triangles whose centroids go in, next from the back
  std::int64_t insertedThisRound_ = 0;
  HybridReport report_;
};

}  // namespace fm
