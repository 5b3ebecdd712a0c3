#include "core/front/front.h"

#include <algorithm>

namespace fm {

constexpr int kLengthClassBits = 5;  // mantissa bits of length^2 that order the queue

void Front::reserveVertices(int n) {
  if (n > static_cast<int>(outHead_.size())) outHead_.resize(static_cast<size_t>(n), -1);
}

int Front::add(int a, int b, int tag, double length2) {
  int e;
  if (!freeIds_.empty()) {
    e = freeIds_.back();
    freeIds_.pop_back();
  } else {
    e = static_cast<int>(edges_.size());
    edges_.emplace_back();
  }
  reserveVertices(std::max(a, b) + 1);
  Edge& edge = edges_[static_cast<size_t>(e)];
  edge.a = a;
  edge.b = b;
  edge.tag = tag;
  edge.triangle = -1;
  edge.triangleEdge = -1;
  edge.constrained = false;
  edge.alive = true;
  edge.parked = false;
  edge.nextOut = outHead_[static_cast<size_t>(a)];
  outHead_[static_cast<size_t>(a)] = e;
  ++alive_;
  push(e, length2);
  return e;
}

void Front::setSides(int e, int t, int k, bool constrained) {
  Edge& edge = edges_[static_cast<size_t>(e)];
  edge.triangle = t;
  edge.triangleEdge = k;
  edge.constrained = constrained;
}

void Front::remove(int e) {
  Edge& edge = edges_[static_cast<size_t>(e)];
  int* link = &outHead_[static_cast<size_t>(edge.a)];
  while (*link != e) link = &edges_[static_cast<size_t>(*link)].nextOut;
  *link = edge.nextOut;
  edge.alive = false;
  edge.nextOut = -1;
  ++edge.stamp;
  freeIds_.push_back(e);
  --alive_;
  if (edge.parked) {
    edge.parked = false;
    --parked_;
  }
}

void Front::park(int e) {
  Edge& edge = edges_[static_cast<size_t>(e)];
  if (edge.parked) return;
  edge.parked = true;
  ++edge.stamp;  // its queue entry goes stale
  ++parked_;
}

int Front::find(int a, int b) const {
  for (int e = firstOut(a); e >= 0; e = edges_[static_cast<size_t>(e)].nextOut)
    if (edges_[static_cast<size_t>(e)].b == b) return e;
  return -1;
}

void Front::push(int e, double length2) {
  std::uint64_t bits;
  std::memcpy(&bits, &length2, sizeof bits);
  constexpr int kDroppedMantissaBits = 52 - kLengthClassBits;
  queue_.push_back(
      {bits >> kDroppedMantissaBits, sequence_++, e, edges_[static_cast<size_t>(e)].stamp});
  std::push_heap(queue_.begin(), queue_.end(), later);
}

int Front::popShortest() {
  while (!queue_.empty()) {
    std::pop_heap(queue_.begin(), queue_.end(), later);
    const QueueEntry top = queue_.back();
    queue_.pop_back();
    const Edge& edge = edges_[static_cast<size_t>(top.edge)];
    if (edge.alive && edge.stamp == top.stamp) return top.edge;
  }
  return -1;
}

int Front::peekShortest() {
  while (!queue_.empty()) {
    const QueueEntry& top = queue_.front();
    const Edge& edge = edges_[static_cast<size_t>(top.edge)];
    if (edge.alive && edge.stamp == top.stamp) return top.edge;
    std::pop_heap(queue_.begin(), queue_.end(), later);
    queue_.pop_back();
  }
  return -1;
}

void Front::requeue(int e, double length2) {
  push(e, length2);
}

std::vector<DirectedEdge> Front::edges() const {
  std::vector<DirectedEdge> out;
  out.reserve(static_cast<size_t>(alive_));
  for (const Edge& e : edges_)
    if (e.alive) out.emplace_back(e.a, e.b);
  return out;
}

}  // namespace fm
