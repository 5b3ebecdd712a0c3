#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "core/improve/improve_operation.h"
#include "core/improve/improve_report.h"
#include "core/improve/vertex_mobility.h"
#include "core/improve/vertex_stars.h"

namespace fm {

enum class SmoothingMethod {
  Laplace,   // to the mean of the neighbours, unconditionally: it can invert triangles
  Smart,     // Laplace, kept only if the worst incident radius ratio does not drop and nothing
             // inverts (halved twice before giving up)
  Weighted,  // to the centroid of the incidence polygon (seed 000, slide 13), i.e. the area-
             // weighted mean of its triangles' centroids; a move that would invert is refused
  Optimize,  // maximise the worst incident radius ratio by a local non-smooth ascent
  Spring,    // massive nodes on springy edges whose rest length is the target size, damped;
             // a move that would invert a triangle or make a sliver is refused
};
std::string_view smoothingMethodName(SmoothingMethod m);  // "laplace", "smart", ...
std::optional<SmoothingMethod> parseSmoothingMethod(std::string_view name);

struct SpringOptions {
  // Rest length of the springs: a per-position target size when set, otherwise restLength when
  // > 0, otherwise each vertex's mean edge length at the start (an edge's rest length is the
  // mean of its two ends').
  std::function<double(const Vec2&)> targetSize;
  double restLength = 0.0;
  double timeStep = 0.5;  // in units where mass and stiffness are 1
  double damping = 0.3;   // fraction of the velocity lost per step
  // Springs know nothing of angles: a move may not take the worst radius ratio around the
  // vertex below this floor (or below its old value, when that was lower already).
  double qualityFloor = 0.2;
};

struct SmoothingOptions {
  SmoothingMethod method = SmoothingMethod::Smart;
  int iterations = 3;  // sweeps over the movable vertices
  BoundaryMode boundary = BoundaryMode::Fixed;
  // Vertices that stay where they are besides the boundary's: a domain's isolated vertices,
  // which the mesh must keep at their exact coordinates.
  std::vector<int> pinned;
  // Stop after a sweep in which no vertex moved more than this fraction of its mean edge length.
  double tolerance = 1e-4;
  int ascentSteps = 12;  // Optimize: ascent steps per vertex and sweep
  // When > 0, a sweep visits only the vertices of triangles whose radius ratio is below it: the
  // first sweep those of the poor triangles, each later one those of the poor triangles around
  // the vertices the sweep before moved. The work then follows the number of poor triangles,
  // not the size of the mesh.
  double focusBelow = 0.0;
  SpringOptions spring;
};

// Moves one vertex per step. A sweep moves the movable vertices as a Gauss-Seidel sweep in
// index order does (each sees its neighbours of lower id moved, the others not), visiting them
// level by level: a vertex's level is one more than the highest of its neighbours of lower id.
// No two vertices of a level are neighbours, so stepMany() makes a level's moves on the run's
// threads with the same result as stepping them, for any thread count. It owns the mesh it
// smooths. The connectivity does not change, so the vertex stars, the mobility and the sweep
// order are built once at construction and shared by every copy (clone() copies the mesh and
// the state that steps change).
class Smoothing : public ImproveOperation {
 public:
  explicit Smoothing(TriMesh mesh, const SmoothingOptions& options = {});

  StepEvent step() override;  // a VertexMove
  // Steps the rest of the current level, or `limit` steps if fewer, and returns how many: in
  // parallel for the Laplace, smart and weighted methods (the others step one by one).
  std::int64_t stepMany(std::int64_t limit);
  bool done() const override { return done_; }
  double progress() const override;
  const TriMesh& mesh() const override { return mesh_; }
  std::unique_ptr<Operation> clone() const override { return std::make_unique<Smoothing>(*this); }

  const ImproveCounts& counts() const override { return counts_; }
  TriMesh releaseMesh() override { return std::exchange(mesh_, {}); }
  const SmoothingOptions& options() const { return options_; }

 private:
  // What the sweeps read and never change.
  struct Plan {
    VertexStars stars;
    VertexMobility mobility;
    std::vector<int> order;          // the movable vertices (all, or the first focus), by level
    std::vector<int> levels;         // the level of each position of order
    std::vector<char> canMove;       // per vertex: movable and not pinned
    std::vector<double> targetSize;  // Spring: per vertex
  };

  Vec2 laplaceTarget(int v) const;
  Vec2 weightedTarget(int v) const;
  Vec2 springTarget(int v);
  Vec2 optimizedPosition(int v) const;
  double worstQuality(int v, const Vec2& at) const;
  // worstQuality(v, at) >= bound, stopping at the first triangle below it.
  bool worstAtLeast(int v, const Vec2& at, double bound) const;
  bool keepsOrientation(int v, const Vec2& at) const;
  // Where v goes: the position, whether the move is accepted and how far it goes relative to the
  // mean edge length around v, squared. Reads only v's neighbours (the methods stepMany runs in
  // parallel; Spring and Optimize change state of their own and step one by one).
  struct Trial {
    Vec2 to;
    bool accepted = false;
    double relativeMove2 = 0.0;
  };
  Trial trial(int v);
  Trial trialReadOnly(int v) const;
  double relativeMove2(int v, const Vec2& to) const;
  void apply(int v, const Trial& t);
  bool parallelSafe() const;
  void finishSweep();
  const std::vector<int>& order() const { return focused_ ? focusOrder_ : plan_->order; }

  TriMesh mesh_;
  SmoothingOptions options_;
  std::shared_ptr<const Plan> plan_;
  size_t cursor_ = 0;
  int sweep_ = 0;
  double sweepMaxMove_ = 0.0;  // largest move of this sweep relative to the local edge length
  bool done_ = false;
  bool focused_ = false;           // options_.focusBelow > 0
  std::vector<int> focusOrder_;    // focused: this sweep's vertices, by level
  std::vector<int> focusLevels_;   // focused: the level of each position of focusOrder_
  std::vector<int> movedInSweep_;  // focused: the vertices this sweep moved
  ImproveCounts counts_;
  std::vector<Vec2> velocity_;  // Spring
  // Optimize: reused by every step, so a batch run does not allocate per vertex.
  mutable std::vector<double> scratchRho_;
  mutable std::vector<Vec2> scratchGradient_, scratchActive_;
};

}  // namespace fm
