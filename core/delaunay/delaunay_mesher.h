#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <queue>
#include <set>
#include <string>
#include <vector>

#include "core/delaunay/delaunay_options.h"
#include "core/delaunay/delaunay_triangulation.h"
#include "core/domain/domain.h"
#include "core/domain/domain_topology.h"
#include "core/mesh/tri_mesh.h"
#include "core/operation/operation.h"

namespace fm {

// A triangle refinement left below the angle bound, and why.
struct SmallAngleTriangle {
  std::array<int, 3> corners{-1, -1, -1};  // mesh vertex ids
  double minAngle = 0.0;                   // degrees
  // The input vertex whose angle forces it (Shewchuk's rule: the triangle's shortest edge joins
  // two points equally far from it on its two segments), with that angle; -1 if none.
  int inputVertex = -1;
  double inputAngle = 0.0;  // degrees
  // Its circumcentre encroaches on a segment piece too short to split in double precision (no
  // representable point lies between the piece's ends), so refinement could not go on there.
  bool blockedByShortPiece = false;
};

struct DelaunayReport {
  int inputVertices = 0;
  int duplicateVertices = 0;         // input vertices equal to an earlier one (left unused)
  std::int64_t steinerPoints = 0;    // vertices added by refinement
  std::int64_t segmentSplits = 0;    // of them, on segments
  std::int64_t circumcentres = 0;    // of them, at circumcentres
  std::int64_t smoothed = 0;         // quality pass: Steiner points the final smoothing moved
  std::int64_t rejectedCentres = 0;  // circumcentres refused for the segments they encroach
  int unsplittablePieces = 0;        // segment pieces too short to split in double precision
  double minAngleBound = 0.0;        // the bound asked for (0: none)
  std::vector<SmallAngleTriangle> belowBound;  // every triangle left below it
};

// The Delaunay mesher of a domain, step by step. Triangulate: one input vertex per step (a
// BRIO order, walking from the last triangle), then one segment per step, then one step that
// removes what lies outside the meshed region (a flood fill over unconstrained edges; each
// component is a face of the domain, meshed or not as DomainTopology says). Refine (Ruppert /
// Shewchuk) goes on with one Steiner point per step: encroached segment pieces are split first,
// then bad triangles at their circumcentres, worst first; a circumcentre that would encroach on
// segment pieces is refused and those pieces split instead. Pieces that end at an input vertex
// are split on concentric shells (powers of two from it), and a triangle whose small angle an
// input angle forces is left and reported, as is one whose centre encroaches on a segment piece
// too short to split in double precision (1 ulp long, say): such a piece is left whole and
// refinement goes on elsewhere. A run that needs more Steiner points than its budget stops with an
// error.
//
// Mesh vertices 0..n-1 are the domain's vertices; the triangles' tags are the regions'
// attributes. Every decision goes through the exact predicates; circumcentres and split points
// are rounded constructions.
class DelaunayMesher : public Operation {
 public:
  enum class Mode { Triangulate, Refine };

  DelaunayMesher(std::shared_ptr<const Domain> domain,
                 std::shared_ptr<const DomainTopology> topology, Mode mode,
                 const DelaunayOptions& options = {});

  // The quality pass over another mesher's conforming mesh of the domain (its vertices 0..n-1
  // the domain's): its points are triangulated constrained-Delaunay (what flips would make of
  // it; where it was Delaunay, its own triangles), then only the triangles below the bound or
  // above the area bound are refined, with what their points encroach on; the Steiner points
  // that land off the segments are smoothed at the end, each move kept only if its triangles'
  // worst radius ratio improves and their smallest angle stays at the bound (or what it was).
  // Its vertices keep their ids; the Steiner points follow.
  DelaunayMesher(std::shared_ptr<const Domain> domain,
                 std::shared_ptr<const DomainTopology> topology, const TriMesh& start,
                 const DelaunayOptions& options);

  StepEvent step() override;
  bool done() const override { return phase_ == Phase::Done; }
  double progress() const override;
  const TriMesh& mesh() const override;
  std::int64_t plannedSteps() const override;
  void setRecording(bool on) override;
  std::unique_ptr<Operation> clone() const override;

  const DelaunayReport& report() const { return report_; }
  const DelaunayTriangulation& triangulation() const { return tri_; }
  // True for a triangle slot of the meshed region (after the carving step).
  bool inside(int slot) const;

 private:
  enum class Phase { Insert, Recover, Carve, Refine, Done };
  struct BadTriangle {
    double priority;  // lower first: sin^2 of the smallest angle, or 1 + bound / area
    int slot;
    std::array<int, 3> corners;
    bool operator<(const BadTriangle& other) const { return priority > other.priority; }
  };

  StepEvent insertStep();
  StepEvent recoverStep();
  StepEvent carveStep();
  StepEvent refineStep();
  StepEvent splitSegment(int a, int b, InsertionStep::Reason reason,
                         const std::array<int, 3>& badTriangle, const Vec2& centre);
  void finish();

  double areaBound(int slot) const;
  bool encroachedBy(int a, int b, const Vec2& p) const;
  void checkTriangle(int slot, bool segments = true);
  void smoothSteinerPoints();
  void checkNewTriangles();
  // The input vertex whose angle forces the small angle of triangle `slot`, or -1.
  int forcingVertex(int slot, double* inputAngle) const;
  void segmentsOf(int v, int out[2], int& count) const;
  bool isInput(int v) const {
    return v >= DelaunayTriangulation::kFirstVertex &&
           v < DelaunayTriangulation::kFirstVertex + inputCount_;
  }
  void fillInsertion(InsertionStep& step) const;
  OperationError failure(OperationError::Kind kind, const std::string& message, const Vec2& where);

  std::shared_ptr<const Domain> domain_;
  std::shared_ptr<const DomainTopology> topology_;
  Mode mode_;
  DelaunayOptions options_;
  double sin2Bound_ = 0.0;
  std::int64_t budget_ = 0;
  int inputCount_ = 0;
  int startCount_ = 0;  // the domain's vertices and the points of the mesh the pass started from
  bool local_ = false;  // the quality pass: only bad triangles start the refinement
  bool recording_ = false;

  DelaunayTriangulation tri_;
  Phase phase_ = Phase::Insert;
  std::vector<int> order_;
  size_t nextVertex_ = 0;
  std::vector<int> segmentOrder_;
  size_t nextSegment_ = 0;
  std::vector<int> kernelVertex_;   // per domain vertex: its vertex in tri_
  std::vector<int> vertexSegment_;  // per tri_ vertex: the segment a Steiner point lies on, or -1
  std::vector<std::vector<int>> inputSegments_;  // per domain vertex: the segments at it
  std::deque<std::array<int, 2>> encroached_;
  std::set<std::array<int, 2>> unsplittable_;  // pieces (lower id first) left whole
  std::set<std::array<int, 3>> blocked_;       // bad triangles left for an unsplittable piece
  std::priority_queue<BadTriangle> bad_;
  DelaunayTriangulation::Cavity cavity_;
  DelaunayReport report_;

  mutable TriMesh mesh_;
  mutable bool meshStale_ = true;
};

}  // namespace fm
