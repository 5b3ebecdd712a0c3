#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "core/operation/step_event.h"

namespace fm {

// The advancing front (seed 000, slide 7): oriented edges with the unmeshed region on their
// left. In a valid front every node has as many outgoing as incoming edges, so the front is a
// union of closed loops. Edges live in a pool whose ids are reused; a min-heap on squared length
// with lazy deletion gives the shortest edge first.
class Front {
 public:
  struct Edge {
    int a = -1;                // from
    int b = -1;                // to
    int tag = 0;               // the tag of the triangles built on it (the region on its left)
    int triangle = -1;         // the mesh triangle on its right, if any (for the neighbour table)
    int triangleEdge = -1;     // which edge of that triangle it is
    bool constrained = false;  // it lies on a domain segment
    int nextOut = -1;          // the next front edge leaving a
    std::uint32_t stamp = 0;   // bumped when the id is freed: tells stale heap entries apart
    bool alive = false;
    bool parked = false;  // on the front but off the queue for good (see park)
  };

  // Makes room for vertex ids below n (ids grow as the mesher adds points).
  void reserveVertices(int n);

  // Adds a -> b and queues it by its squared length; returns its id.
  int add(int a, int b, int tag, double length2);
  // Records the triangle on the right of edge e (edge k of triangle t) and whether e is on a
  // segment.
  void setSides(int e, int t, int k, bool constrained);
  void remove(int e);
  // Takes a queued or popped edge off the queue for good; it stays on the front (a mesher
  // restricted to a box parks the edges it cannot advance there).
  void park(int e);
  // The edge a -> b, or -1.
  int find(int a, int b) const;

  // Takes the shortest queued edge off the queue (it stays on the front); -1 when none is left.
  int popShortest();
  // The edge popShortest would return next, left on the queue; -1 when none is left. It only
  // drops stale entries, which popShortest would skip anyway.
  int peekShortest();
  // Puts an edge taken by popShortest back on the queue.
  void requeue(int e, double length2);

  bool empty() const { return alive_ == 0; }
  int size() const { return alive_; }
  int queuedCount() const { return alive_ - parked_; }  // alive edges not parked
  const Edge& edge(int e) const { return edges_[static_cast<size_t>(e)]; }
  int idLimit() const { return static_cast<int>(edges_.size()); }  // every id is below this
  int firstOut(int v) const {
    return v < static_cast<int>(outHead_.size()) ? outHead_[static_cast<size_t>(v)] : -1;
  }
  // The alive edges in id order.
  std::vector<DirectedEdge> edges() const;

 private:
  // Edges within about 1% of each other's length come out first in, first out: the front then
  // advances in layers, which keeps the equilateral pattern regular (strict shortest-first lets
  // rounding noise in the lengths scramble the order).
  struct QueueEntry {
    std::uint64_t lengthClass;  // the top bits of length^2 (monotone for positive doubles)
    std::uint64_t sequence;     // insertion order
    int edge;
    std::uint32_t stamp;
  };
  static bool later(const QueueEntry& x, const QueueEntry& y) {
    return x.lengthClass > y.lengthClass ||
           (x.lengthClass == y.lengthClass && x.sequence > y.sequence);
  }
  void push(int e, double length2);

  std::vector<Edge> edges_;
  std::vector<int> freeIds_;
  std::vector<int> outHead_;
  std::vector<QueueEntry> queue_;
  std::uint64_t sequence_ = 0;
  int alive_ = 0;
  int parked_ = 0;
};

}  // namespace fm
