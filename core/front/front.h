#pragma once

#include <cstdint>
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
    int a = -1;               // from
    int b = -1;               // to
    int tag = 0;              // the tag of the triangles built on it (the region on its left)
    int nextOut = -1;         // the next front edge leaving a
    std::uint32_t stamp = 0;  // bumped when the id is freed: tells stale heap entries apart
    bool alive = false;
  };

  // Makes room for vertex ids below n (ids grow as the mesher adds points).
  void reserveVertices(int n);
  void reserveEdges(int n);

  // Adds a -> b and queues it by its squared length; returns its id.
  int add(int a, int b, int tag, double length2);
  void remove(int e);
  // The edge a -> b, or -1.
  int find(int a, int b) const;

  // Takes the shortest queued edge off the queue (it stays on the front); -1 when none is left.
  int popShortest();
  // Puts an edge taken by popShortest back on the queue.
  void requeue(int e, double length2);

  bool empty() const { return alive_ == 0; }
  int size() const { return alive_; }
  const Edge& edge(int e) const { return edges_[static_cast<size_t>(e)]; }
  int idLimit() const { return static_cast<int>(edges_.size()); }  // every id is below this
  int firstOut(int v) const {
    return v < static_cast<int>(outHead_.size()) ? outHead_[static_cast<size_t>(v)] : -1;
  }
  // The alive edges in id order.
  std::vector<DirectedEdge> edges() const;

 private:
  struct QueueEntry {
    double length2;
    int edge;
    std::uint32_t stamp;
  };
  static bool later(const QueueEntry& x, const QueueEntry& y) {
    return x.length2 > y.length2 || (x.length2 == y.length2 && x.edge > y.edge);
  }
  void push(int e, double length2);

  std::vector<Edge> edges_;
  std::vector<int> freeIds_;
  std::vector<int> outHead_;
  std::vector<QueueEntry> queue_;
  int alive_ = 0;
};

}  // namespace fm
