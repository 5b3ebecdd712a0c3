#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "core/geometry/bbox.h"
#include "core/geometry/directed_edge.h"
#include "core/geometry/vec2.h"
#include "core/operation/operation_error.h"

// The typed records an Operation's step() returns. They carry what a viewer draws and a trace
// stores, with vertex ids into the operation's mesh.
namespace fm {

// Why the advancing front kept or rejected a candidate apex for its base edge.
enum class Verdict {
  Accepted,         // the chosen apex
  CrossesFront,     // AC or BC properly crosses a front edge (or passes through a front node)
  Inverted,         // ABC is not strictly counter-clockwise
  ContainsNode,     // a front node lies inside ABC
  TooCloseToFront,  // a new point too close to a front edge for the local size
  TooCloseToNode,   // a new point too close to a front node for the local size
  LowerScore,       // valid, but another candidate scored higher
  IsBaseVertex,     // the candidate is A or B itself
  OutsideWall,      // the triangle would leave the box the mesher is restricted to
};
const char* verdictName(Verdict v);

struct Candidate {
  int vertex = -1;  // mesh vertex id; -1 for the new point Opt
  Vec2 position{0, 0};
  Verdict verdict = Verdict::LowerScore;
  double score = 0.0;
};

// One advancing-front step: one triangle. The vectors are filled only when the operation was
// asked to record steps; the base edge, the triangle and the counters are always set.
struct FrontStep {
  std::int64_t step = 0;  // 0-based index of this step
  DirectedEdge base{-1, -1};
  Vec2 opt{0, 0};
  std::vector<double> radii;  // every candidate-ball radius tried, in order
  std::vector<Candidate> candidates;
  int chosen = -1;  // mesh vertex id of the apex (after creation, if new)
  Vec2 apex{0, 0};  // the apex's position
  bool newVertex = false;
  bool fallback = false;  // the constrained-Delaunay fallback chose the apex
  std::array<int, 3> triangle{-1, -1, -1};
  int triangleId = -1;
  std::vector<DirectedEdge> removed;  // front edges removed by this step
  std::vector<DirectedEdge> added;    // front edges added by this step
  std::int64_t frontSize = 0;         // front edges after the step
};

// One event of the divide-and-conquer mesher, in this order: the cuts breadth first; each leaf's
// start and end, leaves from the low side to the high side of every cut; each merge's start and
// end, lower merges first. Triangles join the mesh at the End events.
struct PartitionEvent {
  enum class Kind { Cut, LeafStart, LeafEnd, MergeStart, MergeEnd };
  Kind kind = Kind::Cut;
  int node = -1;  // partition-tree node id (1 = the root); also the tag of the triangles it makes
  int parent = -1;
  int depth = 0;
  BBox box;   // the node's box: its triangles' vertices lie strictly inside (but the root's)
  BBox wall;  // its box less the empty zones: where its triangles go
  bool seeded = false;           // a leaf that starts from one triangle (no front inside it)
  int axis = -1;                 // Cut: 0 = the line x = position, 1 = y = position
  double position = 0.0;         // Cut: the cut line's coordinate
  double zoneWidth = 0.0;        // Cut: the empty zone's width on each side of the line
  int trianglesMade = 0;         // LeafEnd / MergeEnd
  std::vector<int> triangleIds;  // LeafEnd / MergeEnd: the triangles this node made
  // LeafStart / MergeStart: the front it starts from (MergeStart: what its children exposed,
  // and its own domain edges); LeafEnd / MergeEnd: what it exposed to its parent.
  std::vector<DirectedEdge> front;
};

// One smoothing move of a vertex.
struct VertexMove {
  int vertex = -1;
  Vec2 from{0, 0};
  Vec2 to{0, 0};
  bool accepted = false;  // false: the move was tried and refused (the vertex stayed at from)
};

// One edge flip: edge (a, b) shared by triangles t0 and t1 became (c, d).
struct EdgeFlip {
  int t0 = -1, t1 = -1;
  int a = -1, b = -1;
  int c = -1, d = -1;
};

// One point insertion (Delaunay triangulation and refinement, edge splits...).
struct InsertionStep {
  // Why the point went in.
  enum class Reason {
    InputVertex,        // a domain vertex of a constrained Delaunay triangulation
    EncroachedSegment,  // the midpoint (or shell point) of a segment piece a vertex encroached
    RejectedCentre,     // a segment split instead of a circumcentre that would encroach on it
    BadAngle,           // the circumcentre of a triangle whose smallest angle is below the bound
    TooLarge,           // the circumcentre of a triangle larger than its area bound
  };
  Reason reason = Reason::InputVertex;
  int vertex = -1;  // the new vertex; for an input vertex its id (an equal earlier one if any)
  Vec2 position{0, 0};
  std::vector<int> trianglesRemoved;  // ids, where the operation's triangle ids are stable
  std::vector<int> trianglesAdded;
  std::array<int, 2> segment{-1, -1};          // the segment piece split (its two vertices)
  std::array<int, 3> badTriangle{-1, -1, -1};  // the triangle that asked for the point
  Vec2 centre{0, 0};  // RejectedCentre: the circumcentre that was not inserted
  // Filled when recording: the corners of the triangles the point's cavity removed and of those
  // made around it.
  std::vector<std::array<int, 3>> cavity;
  std::vector<std::array<int, 3>> fan;
};

// One constrained edge recovered: the triangles that segment crossed, removed, and the
// constrained Delaunay triangles put in their place (corners filled when recording).
struct SegmentRecovery {
  int segment = -1;  // the domain segment
  int a = -1, b = -1;
  std::vector<std::array<int, 3>> removed;
  std::vector<std::array<int, 3>> added;
};

// One local change of the mesh cleanup. Ids stay dense: the last vertex takes the removed
// vertex's id, and the last triangles take the removed triangles' ids.
struct LocalEdit {
  enum class Kind {
    EdgeCollapse,   // removedVertex merged into keptVertex, which now sits at `position`
    VertexRemoval,  // a valence-3 vertex removed, its three triangles replaced by one
  };
  Kind kind = Kind::EdgeCollapse;
  int removedVertex = -1;  // its id before the edit
  int keptVertex = -1;     // EdgeCollapse only (its id after the edit)
  Vec2 position{0, 0};
  std::array<int, 2> removedTriangles{-1, -1};  // ids before the edit
  // Renumbering: (old id, new id) of each triangle moved into a freed slot, -1 when none.
  std::array<std::pair<int, int>, 2> movedTriangles{{{-1, -1}, {-1, -1}}};
  int movedVertex = -1;  // old id of the vertex that now has removedVertex's id, -1 when none
  // Filled when recording: every triangle (id after the edit) whose corners changed, i.e. the
  // kept vertex's triangles, those moved into freed slots and those of the renumbered vertex.
  // A viewer redraws them, the points keptVertex and removedVertex, and cuts its arrays to the
  // mesh's counts.
  std::vector<int> changedTriangles;
};

using StepEvent = std::variant<std::monostate, FrontStep, PartitionEvent, VertexMove, EdgeFlip,
                               InsertionStep, OperationError, LocalEdit, SegmentRecovery>;

}  // namespace fm
