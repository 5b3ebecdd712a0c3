#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/domain/domain.h"
#include "core/domain/domain_topology.h"
#include "core/front/front.h"
#include "core/front/front_index.h"
#include "core/front/front_options.h"
#include "core/front/front_view.h"
#include "core/operation/operation.h"
#include "core/sizing/size_field.h"

namespace fm {

// The advancing-front mesher (seed 000, slides 8-10 and 18), one triangle per step():
// the shortest front edge AB; Opt on its inward normal at the local size; candidates in a ball
// around Opt that doubles while nothing in it is valid; exact crossing, orientation and
// containment checks; proximity rejection of new points; the best-scoring candidate, with a
// preference for existing nodes; the front updated with cancellation of reversed edges.
// When the ball has doubled maxBallDoublings times in vain, the constrained-Delaunay choice among
// the visible front nodes decides, which always exists for a valid front, so the run ends.
// A broken front is an OperationError event, never a hang.
class AdvancingFront final : public Operation, public FrontView {
 public:
  // A front edge to start from, with the tag of the triangles that will be built on its side.
  struct SeedEdge {
    DirectedEdge edge;
    int tag = 0;
  };

  // A box the mesher may not leave, for meshing one part of a domain (divide and conquer): every
  // vertex of a new triangle lies strictly inside `box`, and farther than zone[i] * s from side i
  // (x min, x max, y min, y max), s being the step's local size: an empty zone left beside the
  // box's walls. A front edge that cannot advance there (its ends or its Opt outside, or no valid
  // apex inside) is exposed: it stays on the front but leaves the queue, and the run is done when
  // only exposed edges are left. The front may then be open (pieces of loops). Obstacles are
  // edges of other parts that pass through the box (each with an end not strictly inside it):
  // never crossed, never advanced, never exposed. A walled run has no constrained-Delaunay
  // fallback: what it cannot do, it exposes. Nor does it make a triangle of radius ratio below
  // minQuality: it exposes that edge too, for a run with more room (a merge) to advance.
  struct Wall {
    BBox box;
    std::array<double, 4> zone{0.0, 0.0, 0.0, 0.0};
    std::vector<DirectedEdge> obstacles;
    double minQuality = 0.0;
  };

  // Meshes a domain validate() accepted: the mesh's vertices 0..n-1 are the domain's vertices,
  // its segments the domain segments that border the meshed region (with their markers), and the
  // isolated vertices inside the region become mesh vertices. Triangles are tagged with the
  // attribute of their region.
  AdvancingFront(const Domain& domain, const DomainTopology& topology,
                 std::shared_ptr<const SizeField> size, const FrontOptions& options = {});

  // Starts from any front: the points (copied into the mesh), the oriented edges with the region
  // to mesh on their left, the free vertices to embed, and the segments to keep as constrained
  // mesh edges. index: the spatial index to use (empty: the default BucketGrid). The mesh's
  // neighbour table is kept up to date step by step (it covers the triangles made here).
  // wall: restrict the run to a box (see Wall); without one the front must be closed loops.
  AdvancingFront(std::vector<Vec2> points, const std::vector<SeedEdge>& edges,
                 const std::vector<int>& freeVertices, std::vector<Segment> segments,
                 std::shared_ptr<const SizeField> size, const FrontOptions& options = {},
                 std::unique_ptr<FrontIndex> index = nullptr, std::optional<Wall> wall = {});

  // Fill the FrontStep records (radii, candidates, front edges removed and added). Off by
  // default: batch runs do not pay for them.
  void setRecording(bool on) override { recording_ = on; }

  // Room for this many more triangles (and their new vertices) before any array grows: a run
  // whose size is known ahead (a divide and conquer leaf) then fills its arrays in place, instead
  // of copying them at every doubling into fresh memory, whose first touch costs most of that on
  // a virtual machine.
  void reserve(std::size_t triangles);

  // A snapshot: a copy of the whole state, with its own index (the size field is shared); null
  // only when the index cannot be copied.
  std::unique_ptr<Operation> clone() const override;

  StepEvent step() override;
  bool done() const override { return failed_ || (front_.queuedCount() == 0 && !pendingError_); }
  double progress() const override;
  const TriMesh& mesh() const override { return mesh_; }
  // Moves the mesh out (after the run); the operation is then spent.
  TriMesh takeMesh() { return std::move(mesh_); }

  bool failed() const { return failed_; }
  const Front& front() const override { return front_; }
  std::int64_t stepsTaken() const { return steps_; }
  // The front edge the next step will build on (the queue's head), or -1 when done.
  int nextBaseEdge() override { return done() ? -1 : front_.peekShortest(); }
  int fallbackSteps() const { return fallbackSteps_; }
  // The vertices not yet reached by the front (isolated domain vertices).
  std::vector<int> freeVertices() const override;
  void* view(const std::type_info& type) override {
    return type == typeid(FrontView) ? static_cast<FrontView*>(this) : nullptr;
  }
  // The front edges a walled run could not advance (after the run: the whole front but the
  // obstacles), in front-id order.
  std::vector<DirectedEdge> exposedEdges() const;

 private:
  struct Apex {
    int vertex = -1;  // -1 for the new point
    Vec2 position{0, 0};
    bool fallback = false;
  };
  struct Scored {
    int vertex;  // -1 for the new point
    double score;
    double rho;       // its triangle's radius ratio (the score less the existing-node bonus)
    int recordIndex;  // its entry in the step record, when recording
  };

  // Owns the index; a copy holds a clone of it (null when the index cannot be copied), so the
  // mesher's implicit copy is a snapshot that steps on its own.
  class OwnedIndex {
   public:
    OwnedIndex() = default;
    explicit OwnedIndex(std::unique_ptr<FrontIndex> index) : index_(std::move(index)) {}
    OwnedIndex(const OwnedIndex& other) : index_(other.index_ ? other.index_->clone() : nullptr) {}
    OwnedIndex(OwnedIndex&&) = default;
    OwnedIndex& operator=(const OwnedIndex&) = delete;
    OwnedIndex& operator=(OwnedIndex&&) = default;
    OwnedIndex& operator=(std::unique_ptr<FrontIndex> index) {
      index_ = std::move(index);
      return *this;
    }
    FrontIndex* operator->() const { return index_.get(); }
    explicit operator bool() const { return static_cast<bool>(index_); }

   private:
    std::unique_ptr<FrontIndex> index_;
  };

  AdvancingFront(const AdvancingFront&) = default;
  void initialise(const std::vector<SeedEdge>& edges, const std::vector<int>& freeVertices,
                  const std::vector<DirectedEdge>& obstacles);
  int addFrontEdge(int a, int b, int tag);
  void attach(int t, int k, int e);
  void removeFrontEdge(int e);
  BBox edgeBox(int a, int b) const;
  void gather(const BBox& box);
  Verdict checkTriangle(int a, int b, int c, const Vec2& C, int base) const;
  Verdict checkNewPoint(int a, int b, const Vec2& p, double s, int base) const;
  std::optional<Apex> chooseApex(int base, int a, int b, FrontStep* record);
  std::optional<Apex> fallbackApex(int base, int a, int b, FrontStep* record);
  // The error of `kind`, its form naming the edge a->b as {0}->{1}; the run ends.
  OperationError fail(OperationError::Kind kind, std::string form, int a, int b);
  void growVertexArrays();
  static bool strictlyInside(const BBox& box, const Vec2& p) {
    return p.x() > box.min.x() && p.x() < box.max.x() && p.y() > box.min.y() && p.y() < box.max.y();
  }
  bool insideWall(const Vec2& p) const { return strictlyInside(wallBox_, p); }

  TriMesh mesh_;
  Front front_;
  OwnedIndex index_;
  std::shared_ptr<const SizeField> size_;
  FrontOptions options_;
  bool recording_ = false;
  bool walled_ = false;
  BBox wallBox_;
  std::array<double, 4> wallZone_{0.0, 0.0, 0.0, 0.0};
  double wallMinQuality_ = 0.0;
  int obstacles_ = 0;  // front ids 0 .. obstacles_ - 1, parked from the start

  std::vector<int> freeSlot_;      // per vertex: its slot in freeVertices_, or -1
  std::vector<int> freeVertices_;  // per slot: the vertex, or -1 once it joined the front
  int freeLeft_ = 0;

  // Scratch reused by every step (no allocation once warm).
  std::vector<int> nearItems_;
  std::vector<int> nearNodes_;
  std::vector<int> nearEdges_;
  std::vector<Scored> pending_;
  std::vector<int> fallbackNodes_;
  std::vector<std::uint32_t> gatherStamp_;  // per vertex: the gather that listed it
  std::vector<std::uint32_t> evalStamp_;    // per vertex: the step that evaluated it
  std::uint32_t gatherCounter_ = 0;
  std::uint32_t stepCounter_ = 0;

  std::int64_t steps_ = 0;
  std::int64_t maxSteps_ = 0;
  int fallbackSteps_ = 0;
  double totalArea_ = 0.0;  // enclosed by the starting front (walled: the wall box's useful part)
  double meshedArea_ = 0.0;
  bool failed_ = false;
  std::optional<OperationError> pendingError_;  // found while starting, reported by step()
};

}  // namespace fm
