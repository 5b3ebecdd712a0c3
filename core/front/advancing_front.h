#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/domain/domain.h"
#include "core/domain/domain_topology.h"
#include "core/front/front.h"
#include "core/front/front_index.h"
#include "core/operation/operation.h"
#include "core/pipeline/mesh_options.h"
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
class AdvancingFront final : public Operation {
 public:
  // A front edge to start from, with the tag of the triangles that will be built on its side.
  struct SeedEdge {
    DirectedEdge edge;
    int tag = 0;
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
  AdvancingFront(std::vector<Vec2> points, const std::vector<SeedEdge>& edges,
                 const std::vector<int>& freeVertices, std::vector<Segment> segments,
                 std::shared_ptr<const SizeField> size, const FrontOptions& options = {},
                 std::unique_ptr<FrontIndex> index = nullptr);

  // Fill the FrontStep records (radii, candidates, front edges removed and added). Off by
  // default: batch runs do not pay for them.
  void setRecording(bool on) { recording_ = on; }
  bool recording() const { return recording_; }

  StepEvent step() override;
  bool done() const override { return failed_ || (front_.empty() && !pendingError_); }
  double progress() const override;
  const TriMesh& mesh() const override { return mesh_; }
  // Moves the mesh out (after the run); the operation is then spent.
  TriMesh takeMesh() { return std::move(mesh_); }

  bool failed() const { return failed_; }
  const Front& front() const { return front_; }
  std::int64_t stepsTaken() const { return steps_; }
  int fallbackSteps() const { return fallbackSteps_; }
  // The vertices not yet reached by the front (isolated domain vertices).
  std::vector<int> freeVertices() const;

 private:
  struct Apex {
    int vertex = -1;  // -1 for the new point
    Vec2 position{0, 0};
    bool fallback = false;
  };
  struct Scored {
    int vertex;  // -1 for the new point
    double score;
    int recordIndex;  // its entry in the step record, when recording
  };

  void initialise(const std::vector<SeedEdge>& edges, const std::vector<int>& freeVertices);
  int addFrontEdge(int a, int b, int tag);
  void attach(int t, int k, int e);
  void removeFrontEdge(int e);
  BBox edgeBox(int a, int b) const;
  void gather(const BBox& box);
  Verdict checkTriangle(int a, int b, int c, const Vec2& C, int base) const;
  Verdict checkNewPoint(int a, int b, const Vec2& p, double s, int base) const;
  std::optional<Apex> chooseApex(int base, int a, int b, FrontStep* record);
  std::optional<Apex> fallbackApex(int base, int a, int b, FrontStep* record);
  OperationError fail(std::string message, int a, int b);
  void growVertexArrays();

  TriMesh mesh_;
  Front front_;
  std::unique_ptr<FrontIndex> index_;
  std::shared_ptr<const SizeField> size_;
  FrontOptions options_;
  bool recording_ = false;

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
  double totalArea_ = 0.0;
  double meshedArea_ = 0.0;
  bool failed_ = false;
  std::optional<OperationError> pendingError_;  // found while starting, reported by step()
};

}  // namespace fm
