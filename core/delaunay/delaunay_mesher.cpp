#include "core/delaunay/delaunay_mesher.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/delaunay/insertion_order.h"
#include "core/geometry/predicates.h"

namespace fm {

namespace {

constexpr int kFirst = DelaunayTriangulation::kFirstVertex;
constexpr int kNone = DelaunayTriangulation::kNone;

double degrees(double radians) {
  return radians * 180.0 / std::numbers::pi;
}

// sin^2 of the smallest angle (opposite the shortest edge): (2 area)^2 over the product of the
// two longer edges' squared lengths.
double sin2MinAngle(const Vec2& a, const Vec2& b, const Vec2& c, double* area) {
  const double la = (b - c).squaredNorm(), lb = (c - a).squaredNorm(), lc = (a - b).squaredNorm();
  const double twiceArea = cross(a, b, c);
  if (area) *area = 0.5 * twiceArea;
  const double shortest = std::min({la, lb, lc});
  const double product = la * lb * lc / shortest;
  return product > 0 ? twiceArea * twiceArea / product : 0.0;
}

Vec2 circumcentre(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 ab = b - a, ac = c - a;
  const double d = 2.0 * (ab.x() * ac.y() - ab.y() * ac.x());
  const double ab2 = ab.squaredNorm(), ac2 = ac.squaredNorm();
  return a + Vec2((ac.y() * ab2 - ab.y() * ac2) / d, (ab.x() * ac2 - ac.x() * ab2) / d);
}

double angleAt(const Vec2& v, const Vec2& p, const Vec2& q) {
  const Vec2 u = p - v, w = q - v;
  return degrees(std::atan2(std::abs(u.x() * w.y() - u.y() * w.x()), u.dot(w)));
}

std::array<int, 3> meshCorners(const std::array<int, 3>& c) {
  return {c[0] - kFirst, c[1] - kFirst, c[2] - kFirst};
}

bool superCorner(const std::array<int, 3>& c) {
  return c[0] < kFirst || c[1] < kFirst || c[2] < kFirst;
}

}  // namespace

DelaunayMesher::DelaunayMesher(std::shared_ptr<const Domain> domain,
                               std::shared_ptr<const DomainTopology> topology, Mode mode,
                               const DelaunayOptions& options)
    : domain_(std::move(domain)),
      topology_(std::move(topology)),
      mode_(mode),
      options_(options),
      tri_(domain_->bounds()) {
  const Domain& d = *domain_;
  inputCount_ = static_cast<int>(d.vertices.size());
  std::vector<Vec2> points;
  points.reserve(d.vertices.size());
  for (const DomainVertex& v : d.vertices) points.push_back(v.position);
  for (const Vec2& p : points) tri_.addPoint(p);
  order_ = brioOrder(points);
  kernelVertex_.resize(d.vertices.size());
  for (int v = 0; v < inputCount_; ++v) kernelVertex_[static_cast<size_t>(v)] = v + kFirst;
  inputSegments_.resize(d.vertices.size());
  for (size_t s = 0; s < d.segments.size(); ++s) {
    const auto& faces = topology_->segmentFaces[s];
    if (faces[0] < 0 && faces[1] < 0) continue;  // left out of the graph (invalid or repeated)
    segmentOrder_.push_back(static_cast<int>(s));
    inputSegments_[static_cast<size_t>(d.segments[s].a)].push_back(static_cast<int>(s));
    inputSegments_[static_cast<size_t>(d.segments[s].b)].push_back(static_cast<int>(s));
  }
  report_.inputVertices = inputCount_;
  if (mode_ == Mode::Refine) {
    report_.minAngleBound = options_.minAngle;
    const double radians = options_.minAngle * std::numbers::pi / 180.0;
    sin2Bound_ = std::sin(radians) * std::sin(radians);
    budget_ = options_.steinerBudget;
    if (budget_ <= 0) {
      // Generous for any input Ruppert's bound reaches, small enough to stop in seconds.
      const double expected =
          1e6 + 100.0 * inputCount_ + 8.0 * areaBoundTriangles(*topology_, options_.maxArea);
      budget_ = static_cast<std::int64_t>(std::min(expected, 2e9));
    }
  }
}

DelaunayMesher::DelaunayMesher(std::shared_ptr<const Domain> domain,
                               std::shared_ptr<const DomainTopology> topology, const TriMesh& start,
                               const DelaunayOptions& options)
    : DelaunayMesher(std::move(domain), std::move(topology), Mode::Refine, options) {
  local_ = true;
  std::vector<Vec2> points(tri_.points().begin() + kFirst, tri_.points().end());
  for (int v = inputCount_; v < start.numPoints(); ++v) {
    tri_.addPoint(start.point(v));
    points.push_back(start.point(v));
  }
  order_ = brioOrder(points);
}

std::unique_ptr<Operation> DelaunayMesher::clone() const {
  return std::make_unique<DelaunayMesher>(*this);
}

void DelaunayMesher::setRecording(bool on) {
  recording_ = on;
  tri_.setRecording(on);
}

std::int64_t DelaunayMesher::plannedSteps() const {
  if (mode_ == Mode::Refine) return -1;
  return static_cast<std::int64_t>(order_.size() + segmentOrder_.size()) + 1;
}

double DelaunayMesher::progress() const {
  const double n = std::max<double>(1.0, static_cast<double>(order_.size()));
  const double m = std::max<double>(1.0, static_cast<double>(segmentOrder_.size()));
  const double share = mode_ == Mode::Refine ? 0.5 : 1.0;
  switch (phase_) {
    case Phase::Insert:
      return share * 0.7 * static_cast<double>(nextVertex_) / n;
    case Phase::Recover:
      return share * (0.7 + 0.29 * static_cast<double>(nextSegment_) / m);
    case Phase::Carve:
      return share * 0.99;
    case Phase::Refine: {
      const double added = static_cast<double>(report_.steinerPoints);
      const double queued = static_cast<double>(bad_.size() + encroached_.size());
      return share + (1.0 - share) * added / (added + queued + 1.0);
    }
    case Phase::Done:
      break;
  }
  return 1.0;
}

bool DelaunayMesher::inside(int slot) const {
  const int tag = tri_.tag(slot);
  return tag >= 0 && topology_->faceMeshed[static_cast<size_t>(tag)];
}

OperationError DelaunayMesher::failure(OperationError::Kind kind, const std::string& message,
                                       const Vec2& where) {
  phase_ = Phase::Done;
  meshStale_ = true;
  return operationError(kind, message, where);
}

StepEvent DelaunayMesher::step() {
  meshStale_ = true;
  switch (phase_) {
    case Phase::Insert:
      return insertStep();
    case Phase::Recover:
      return recoverStep();
    case Phase::Carve:
      return carveStep();
    case Phase::Refine:
      return refineStep();
    case Phase::Done:
      break;
  }
  return std::monostate{};
}

void DelaunayMesher::fillInsertion(InsertionStep& step) const {
  if (!recording_) return;
  const auto& change = tri_.lastChange();
  for (const auto& c : change.removed)
    if (!superCorner(c)) step.cavity.push_back(meshCorners(c));
  for (int t : change.added)
    if (!superCorner(tri_.corners(t))) step.fan.push_back(meshCorners(tri_.corners(t)));
}

StepEvent DelaunayMesher::insertStep() {
  const int v = order_[nextVertex_++];
  if (nextVertex_ == order_.size()) phase_ = Phase::Recover;
  const int kernel = v + kFirst;
  if (nextVertex_ == 1) startCount_ = static_cast<int>(order_.size());
  const DelaunayTriangulation::Insertion inserted = tri_.insertVertex(kernel);
  InsertionStep step;
  step.reason = InsertionStep::Reason::InputVertex;
  step.position = tri_.point(kernel);
  if (inserted.vertex == kNone)
    return failure(OperationError::Kind::NotInserted,
                   "vertex " + std::to_string(v + domain_->idBase) + " could not be inserted",
                   step.position);
  if (inserted.existing) {
    if (v < inputCount_) kernelVertex_[static_cast<size_t>(v)] = inserted.vertex;
    ++report_.duplicateVertices;
  } else {
    fillInsertion(step);
  }
  step.vertex = inserted.vertex - kFirst;
  if (phase_ == Phase::Recover && segmentOrder_.empty()) phase_ = Phase::Carve;
  return step;
}

StepEvent DelaunayMesher::recoverStep() {
  const int s = segmentOrder_[nextSegment_++];
  if (nextSegment_ == segmentOrder_.size()) phase_ = Phase::Carve;
  const Segment& seg = domain_->segments[static_cast<size_t>(s)];
  const int a = kernelVertex_[static_cast<size_t>(seg.a)];
  const int b = kernelVertex_[static_cast<size_t>(seg.b)];
  SegmentRecovery step;
  step.segment = s;
  step.a = a - kFirst;
  step.b = b - kFirst;
  if (a == b) return step;
  if (!tri_.insertConstraint(a, b, s))
    return failure(OperationError::Kind::NotInserted,
                   "segment " + std::to_string(s + domain_->idBase) +
                       " crosses another segment or a vertex on it",
                   0.5 * (tri_.point(a) + tri_.point(b)));
  if (recording_) {
    const auto& change = tri_.lastChange();
    for (const auto& c : change.removed)
      if (!superCorner(c)) step.removed.push_back(meshCorners(c));
    for (int t : change.added)
      if (!superCorner(tri_.corners(t))) step.added.push_back(meshCorners(tri_.corners(t)));
  }
  return step;
}

StepEvent DelaunayMesher::carveStep() {
  // Components of the triangles joined by unconstrained edges; each is one face of the domain.
  const int slots = tri_.numSlots();
  std::vector<int> component(static_cast<size_t>(slots), -1);
  std::vector<int> stack;
  for (int seed = 0; seed < slots; ++seed) {
    if (!tri_.alive(seed) || component[static_cast<size_t>(seed)] >= 0) continue;
    std::vector<int> members;
    bool outer = false;
    int face = -1;
    component[static_cast<size_t>(seed)] = seed;
    stack.push_back(seed);
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      members.push_back(t);
      outer = outer || tri_.touchesSuper(t);
      const auto& c = tri_.corners(t);
      for (int i = 0; i < 3; ++i) {
        if (tri_.constrained(t, i)) {
          if (face < 0) {
            // The face on this side of the segment: the triangle is left of its edge u -> w.
            const int s = tri_.label(t, i);
            const Segment& seg = domain_->segments[static_cast<size_t>(s)];
            const Vec2 along = tri_.point(c[(i + 2) % 3]) - tri_.point(c[(i + 1) % 3]);
            const Vec2 segment = domain_->point(seg.b) - domain_->point(seg.a);
            face = topology_->segmentFaces[static_cast<size_t>(s)][along.dot(segment) > 0 ? 0 : 1];
          }
          continue;
        }
        const int nb = tri_.neighbour(t, i);
        if (nb == kNone || component[static_cast<size_t>(nb)] >= 0) continue;
        component[static_cast<size_t>(nb)] = seed;
        stack.push_back(nb);
      }
    }
    if (outer || face < 0) face = 0;
    for (int t : members) tri_.setTag(t, face);
  }
  phase_ = mode_ == Mode::Refine ? Phase::Refine : Phase::Done;
  if (mode_ == Mode::Refine) {
    for (int t = 0; t < slots; ++t)
      if (tri_.alive(t) && inside(t)) checkTriangle(t, !local_);
    vertexSegment_.assign(static_cast<size_t>(tri_.numVertices()), -1);
  }
  if (phase_ == Phase::Done) finish();
  return std::monostate{};
}

double DelaunayMesher::areaBound(int slot) const {
  double bound = options_.maxArea;
  const int face = tri_.tag(slot);
  const double region = topology_->faceMaxArea[static_cast<size_t>(face)];
  if (region > 0 && (bound <= 0 || region < bound)) bound = region;
  return bound;
}

bool DelaunayMesher::encroachedBy(int a, int b, const Vec2& p) const {
  return (tri_.point(a) - p).dot(tri_.point(b) - p) < 0;
}

void DelaunayMesher::checkTriangle(int slot, bool segments) {
  const auto& c = tri_.corners(slot);
  for (int i = 0; segments && i < 3; ++i)
    if (tri_.constrained(slot, i)) {
      const int a = c[(i + 1) % 3], b = c[(i + 2) % 3];
      if (encroachedBy(a, b, tri_.point(c[i]))) encroached_.push_back({a, b});
    }
  double area = 0.0;
  const double s2 = sin2MinAngle(tri_.point(c[0]), tri_.point(c[1]), tri_.point(c[2]), &area);
  const bool angleBad = s2 < sin2Bound_ && forcingVertex(slot, nullptr) < 0;
  const double bound = areaBound(slot);
  if (angleBad)
    bad_.push({s2, slot, c});
  else if (bound > 0 && area > bound)
    bad_.push({1.0 + bound / area, slot, c});
}

void DelaunayMesher::checkNewTriangles() {
  for (int t : tri_.lastChange().added)
    if (inside(t)) checkTriangle(t);
}

void DelaunayMesher::segmentsOf(int v, int out[2], int& count) const {
  count = 0;
  if (isInput(v)) return;  // handled by the caller through inputSegments_
  const int s =
      v < static_cast<int>(vertexSegment_.size()) ? vertexSegment_[static_cast<size_t>(v)] : -1;
  if (s >= 0) out[count++] = s;
}

int DelaunayMesher::forcingVertex(int slot, double* inputAngle) const {
  const auto& c = tri_.corners(slot);
  int shortest = 0;
  double best = -1.0;
  for (int i = 0; i < 3; ++i) {
    const double l = (tri_.point(c[(i + 1) % 3]) - tri_.point(c[(i + 2) % 3])).squaredNorm();
    if (best < 0 || l < best) {
      best = l;
      shortest = i;
    }
  }
  if (tri_.constrained(slot, shortest)) return -1;
  const int p = c[(shortest + 1) % 3], q = c[(shortest + 2) % 3];
  auto segments = [&](int v) {
    std::vector<int> out;
    if (isInput(v)) return inputSegments_[static_cast<size_t>(v - kFirst)];
    int steiner[2], count = 0;
    segmentsOf(v, steiner, count);
    out.assign(steiner, steiner + count);
    return out;
  };
  const std::vector<int> sp = segments(p), sq = segments(q);
  for (int s1 : sp)
    for (int s2 : sq) {
      if (s1 == s2) continue;
      const Segment& g1 = domain_->segments[static_cast<size_t>(s1)];
      const Segment& g2 = domain_->segments[static_cast<size_t>(s2)];
      int join = -1, end1 = -1, end2 = -1;
      if (g1.a == g2.a || g1.a == g2.b) {
        join = g1.a;
        end1 = g1.b;
        end2 = g2.a == join ? g2.b : g2.a;
      } else if (g1.b == g2.a || g1.b == g2.b) {
        join = g1.b;
        end1 = g1.a;
        end2 = g2.a == join ? g2.b : g2.a;
      }
      if (join < 0) continue;
      const Vec2& j = tri_.point(kernelVertex_[static_cast<size_t>(join)]);
      const double d1 = (tri_.point(p) - j).squaredNorm(), d2 = (tri_.point(q) - j).squaredNorm();
      if (!(d1 < 1.001 * d2 && d1 > 0.999 * d2)) continue;
      // Only an input angle below the bound forces anything; above it, refinement ends.
      const double angle =
          angleAt(domain_->point(join), domain_->point(end1), domain_->point(end2));
      if (!(angle < options_.minAngle)) continue;
      if (inputAngle) *inputAngle = angle;
      return join;
    }
  return -1;
}

StepEvent DelaunayMesher::splitSegment(int a, int b, InsertionStep::Reason reason,
                                       const std::array<int, 3>& badTriangle, const Vec2& centre) {
  auto [t, i] = tri_.findEdge(a, b);
  if (t == kNone) std::tie(t, i) = tri_.findEdge(b, a);
  if (t == kNone || !tri_.constrained(t, i)) return std::monostate{};
  const int s = tri_.label(t, i);
  const Vec2 pa = tri_.point(a), pb = tri_.point(b);
  if (report_.steinerPoints >= budget_)
    return failure(OperationError::Kind::BudgetExhausted,
                   "refinement used its budget of " + std::to_string(budget_) +
                       " Steiner points without meeting the bounds; lower the minimum angle or "
                       "raise the maximum area",
                   0.5 * (pa + pb));
  // Concentric shells: a piece with one input end splits at a power of two from that end, so
  // the pieces of two segments meeting at a small angle end on common circles.
  const double length = (pb - pa).norm();
  Vec2 split = 0.5 * (pa + pb);
  const bool inputA = isInput(a), inputB = isInput(b);
  if (inputA != inputB) {
    const Vec2& origin = inputA ? pa : pb;
    const Vec2& other = inputA ? pb : pa;
    const double distance = std::exp2(std::floor(std::log2(length * (2.0 / 3.0))));
    split = origin + (other - origin) * (distance / length);
  }
  int v = split == pa || split == pb ? kNone : tri_.splitConstrainedEdge(a, b, split);
  if (v == kNone && inputA != inputB) {
    split = 0.5 * (pa + pb);
    if (split != pa && split != pb) v = tri_.splitConstrainedEdge(a, b, split);
  }
  if (v == kNone) {
    // No representable point between its ends: the piece stays whole, and the triangles beside
    // it are left below the bound (finish() reports them).
    if (unsplittable_.insert({std::min(a, b), std::max(a, b)}).second) ++report_.unsplittablePieces;
    return std::monostate{};
  }
  vertexSegment_.resize(static_cast<size_t>(tri_.numVertices()), -1);
  vertexSegment_[static_cast<size_t>(v)] = s;
  ++report_.steinerPoints;
  ++report_.segmentSplits;
  checkNewTriangles();
  InsertionStep step;
  step.reason = reason;
  step.vertex = v - kFirst;
  step.position = split;
  step.segment = {a - kFirst, b - kFirst};
  step.badTriangle = badTriangle;
  step.centre = centre;
  fillInsertion(step);
  return step;
}

StepEvent DelaunayMesher::refineStep() {
  while (!encroached_.empty()) {
    const auto [a, b] = encroached_.front();
    encroached_.pop_front();
    StepEvent event =
        splitSegment(a, b, InsertionStep::Reason::EncroachedSegment, {-1, -1, -1}, Vec2(0, 0));
    if (!std::holds_alternative<std::monostate>(event)) return event;
  }
  while (!bad_.empty()) {
    const BadTriangle top = bad_.top();
    bad_.pop();
    if (!tri_.alive(top.slot) || tri_.corners(top.slot) != top.corners) continue;
    const auto& c = top.corners;
    const Vec2 centre = circumcentre(tri_.point(c[0]), tri_.point(c[1]), tri_.point(c[2]));
    if (!std::isfinite(centre.x()) || !std::isfinite(centre.y())) continue;
    int from = top.slot;
    tri_.findCavity(centre, from, cavity_);
    // Refused: the centre encroaches on a segment piece of its cavity, or lies beyond one.
    // A piece too short to split blocks the centre for good: the triangle is left.
    std::vector<std::array<int, 2>> hit;
    bool blocked = false;
    auto collectHits = [&] {
      hit.clear();
      blocked = false;
      for (const auto& e : cavity_.constrainedBoundary)
        if (encroachedBy(e[0], e[1], centre) ||
            !(orient2d(tri_.point(e[0]), tri_.point(e[1]), centre) > 0)) {
          if (unsplittable_.count({std::min(e[0], e[1]), std::max(e[0], e[1])}))
            blocked = true;
          else
            hit.push_back(e);
        }
    };
    collectHits();
    if (!cavity_.containsPoint && hit.empty() && !blocked) {
      // Beyond an unconstrained edge only (rounding): try from the triangle that holds it.
      from = tri_.locate(centre, top.slot);
      if (!inside(from) || tri_.tag(from) != tri_.tag(top.slot)) continue;
      tri_.findCavity(centre, from, cavity_);
      collectHits();
      if (!cavity_.containsPoint && hit.empty() && !blocked) continue;
    }
    if (hit.empty() && blocked) {
      blocked_.insert(top.corners);
      continue;
    }
    const std::array<int, 3> corners = meshCorners(c);
    if (!hit.empty()) {
      ++report_.rejectedCentres;
      for (const auto& e : hit) encroached_.push_back(e);
      bad_.push(top);
      while (!encroached_.empty()) {
        const auto [a, b] = encroached_.front();
        encroached_.pop_front();
        StepEvent event =
            splitSegment(a, b, InsertionStep::Reason::RejectedCentre, corners, centre);
        if (!std::holds_alternative<std::monostate>(event)) return event;
      }
      continue;
    }
    if (report_.steinerPoints >= budget_)
      return failure(OperationError::Kind::BudgetExhausted,
                     "refinement used its budget of " + std::to_string(budget_) +
                         " Steiner points without meeting the bounds; lower the minimum angle "
                         "or raise the maximum area",
                     centre);
    const int v = tri_.insertInCavity(centre, cavity_);
    if (v == kNone) continue;
    vertexSegment_.resize(static_cast<size_t>(tri_.numVertices()), -1);
    ++report_.steinerPoints;
    ++report_.circumcentres;
    checkNewTriangles();
    InsertionStep step;
    step.reason =
        top.priority < 1.0 ? InsertionStep::Reason::BadAngle : InsertionStep::Reason::TooLarge;
    step.vertex = v - kFirst;
    step.position = centre;
    step.badTriangle = corners;
    fillInsertion(step);
    return step;
  }
  finish();
  return std::monostate{};
}

void DelaunayMesher::finish() {
  phase_ = Phase::Done;
  if (local_) smoothSteinerPoints();
  report_.belowBound.clear();
  if (mode_ != Mode::Refine || sin2Bound_ <= 0) return;
  for (int t = 0; t < tri_.numSlots(); ++t) {
    if (!tri_.alive(t) || !inside(t)) continue;
    const auto& c = tri_.corners(t);
    const double s2 = sin2MinAngle(tri_.point(c[0]), tri_.point(c[1]), tri_.point(c[2]), nullptr);
    if (!(s2 < sin2Bound_)) continue;
    SmallAngleTriangle small;
    small.corners = meshCorners(c);
    small.minAngle = degrees(std::asin(std::sqrt(s2)));
    small.inputVertex = forcingVertex(t, &small.inputAngle);
    small.blockedByShortPiece = blocked_.count(c) > 0;
    report_.belowBound.push_back(small);
  }
}

void DelaunayMesher::smoothSteinerPoints() {
  // The fan's worst radius ratio and smallest angle with v at `at`; false if one inverts.
  auto quality = [&](const std::vector<int>& fan, int v, const Vec2& at, double& minRho,
                     double& minAngle) {
    minRho = 1.0;
    minAngle = 180.0;
    for (int t : fan) {
      std::array<Vec2, 3> p;
      const auto& c = tri_.corners(t);
      for (int k = 0; k < 3; ++k) p[static_cast<size_t>(k)] = c[k] == v ? at : tri_.point(c[k]);
      if (!(orient2d(p[0], p[1], p[2]) > 0)) return false;
      double area = 0;
      const double s2 = sin2MinAngle(p[0], p[1], p[2], &area);
      minAngle = std::min(minAngle, degrees(std::asin(std::sqrt(std::min(1.0, s2)))));
      const double a = (p[1] - p[2]).norm(), b = (p[2] - p[0]).norm(), e = (p[0] - p[1]).norm();
      minRho = std::min(minRho, 16.0 * area * area / (a * b * e * (a + b + e)));
    }
    return true;
  };
  const int first = kFirst + startCount_;
  std::vector<int> fan, ring;
  for (int sweep = 0; sweep < 3; ++sweep)
    for (int v = first; v < tri_.numVertices(); ++v) {
      if (vertexSegment_[static_cast<size_t>(v)] >= 0 || !tri_.inserted(v)) continue;
      fan.clear();
      ring.clear();
      const int start = tri_.triangleOf(v);
      int t = start;
      do {
        const auto& c = tri_.corners(t);
        const int i = c[0] == v ? 0 : c[1] == v ? 1 : 2;
        fan.push_back(t);
        ring.push_back(c[(i + 1) % 3]);
        t = tri_.neighbour(t, (i + 1) % 3);
      } while (t != kNone && t != start && fan.size() < 64);
      if (t != start) continue;
      Vec2 centre(0, 0);
      for (int u : ring) centre += tri_.point(u);
      centre /= static_cast<double>(ring.size());
      double rho0 = 0, angle0 = 0, rho1 = 0, angle1 = 0;
      if (!quality(fan, v, tri_.point(v), rho0, angle0)) continue;
      if (!quality(fan, v, centre, rho1, angle1)) continue;
      if (rho1 > rho0 && angle1 >= std::min(options_.minAngle, angle0)) {
        tri_.movePoint(v, centre);
        ++report_.smoothed;
      }
    }
}

const TriMesh& DelaunayMesher::mesh() const {
  if (!meshStale_) return mesh_;
  mesh_.clear();
  const bool carved = phase_ == Phase::Refine || phase_ == Phase::Done;
  mesh_.points.assign(tri_.points().begin() + kFirst, tri_.points().end());
  auto kept = [&](int t) {
    return t != kNone && tri_.alive(t) && !tri_.touchesSuper(t) && (!carved || inside(t));
  };
  for (int t = 0; t < tri_.numSlots(); ++t) {
    if (!kept(t)) continue;
    const auto c = meshCorners(tri_.corners(t));
    int tag = 0;
    if (carved)
      tag =
          static_cast<int>(std::lround(topology_->faceAttribute[static_cast<size_t>(tri_.tag(t))]));
    mesh_.addTriangle(c[0], c[1], c[2], tag);
    for (int i = 0; i < 3; ++i) {
      if (!tri_.constrained(t, i)) continue;
      const int a = c[(i + 1) % 3], b = c[(i + 2) % 3];
      if (kept(tri_.neighbour(t, i)) && a > b) continue;  // both sides kept: once
      const int marker = domain_->segments[static_cast<size_t>(tri_.label(t, i))].marker;
      mesh_.segments.push_back({a, b, marker});
    }
  }
  mesh_.buildAdjacency();
  meshStale_ = false;
  return mesh_;
}

}  // namespace fm
