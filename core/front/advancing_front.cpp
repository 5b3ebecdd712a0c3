#include "core/front/advancing_front.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/front/bucket_grid.h"
#include "core/geometry/predicates.h"
#include "core/mesh/edge_key.h"
#include "core/mesh/huge_pages.h"
#include "core/quality/triangle_quality.h"

namespace fm {

namespace {

// Closed-box overlap, the cheap reject before any predicate.
bool boxesOverlap(double ax0, double ay0, double ax1, double ay1, double bx0, double by0,
                  double bx1, double by1) {
  return !(bx0 > ax1 || bx1 < ax0 || by0 > ay1 || by1 < ay0);
}

constexpr double kEquilateralAreaFactor = 0.4330127018922193;  // sqrt(3) / 4

// Index items: front edge e is 2e, free vertex slot f is 2f + 1.
int edgeItem(int e) {
  return 2 * e;
}
int freeItem(int slot) {
  return 2 * slot + 1;
}

double segmentDistance2(const Vec2& p, const Vec2& u, const Vec2& v) {
  const Vec2 d = v - u;
  const double length2 = d.squaredNorm();
  double t = length2 > 0 ? (p - u).dot(d) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (u + t * d - p).squaredNorm();
}

}  // namespace

AdvancingFront::AdvancingFront(const Domain& domain, const DomainTopology& topology,
                               std::shared_ptr<const SizeField> size, const FrontOptions& options)
    : size_(std::move(size)), options_(options) {
  mesh_.points.reserve(domain.vertices.size());
  for (const DomainVertex& v : domain.vertices) mesh_.points.push_back(v.position);
  std::vector<bool> bordersRegion(domain.segments.size(), false);
  std::vector<SeedEdge> seeds;
  seeds.reserve(topology.boundaryEdges.size());
  for (const DomainTopology::BoundaryEdge& be : topology.boundaryEdges) {
    int tag = 0;
    if (be.face >= 0 && be.face < static_cast<int>(topology.faceAttribute.size()))
      tag = static_cast<int>(std::lround(topology.faceAttribute[static_cast<size_t>(be.face)]));
    seeds.push_back({be.edge, tag});
    if (be.segment >= 0 && be.segment < static_cast<int>(bordersRegion.size()))
      bordersRegion[static_cast<size_t>(be.segment)] = true;
  }
  for (size_t s = 0; s < domain.segments.size(); ++s)
    if (bordersRegion[s]) mesh_.segments.push_back(domain.segments[s]);
  index_ = std::make_unique<BucketGrid>(domain.bounds(), *size_);
  initialise(seeds, topology.isolatedVertices, {});
}

AdvancingFront::AdvancingFront(std::vector<Vec2> points, const std::vector<SeedEdge>& edges,
                               const std::vector<int>& freeVertices, std::vector<Segment> segments,
                               std::shared_ptr<const SizeField> size, const FrontOptions& options,
                               std::unique_ptr<FrontIndex> index, std::optional<Wall> wall)
    : index_(std::move(index)), size_(std::move(size)), options_(options) {
  mesh_.points = std::move(points);
  mesh_.segments = std::move(segments);
  if (!index_) {
    BBox bounds;
    for (const Vec2& p : mesh_.points) bounds.extend(p);
    index_ = std::make_unique<BucketGrid>(bounds, *size_);
  }
  if (wall) {
    walled_ = true;
    wallBox_ = wall->box;
    wallZone_ = wall->zone;
    wallMinQuality_ = wall->minQuality;
    initialise(edges, freeVertices, wall->obstacles);
  } else {
    initialise(edges, freeVertices, {});
  }
}

std::unique_ptr<Operation> AdvancingFront::clone() const {
  std::unique_ptr<AdvancingFront> copy(new AdvancingFront(*this));
  if (!copy->index_) return nullptr;
  return copy;
}

void AdvancingFront::initialise(const std::vector<SeedEdge>& edges,
                                const std::vector<int>& freeVertices,
                                const std::vector<DirectedEdge>& obstacles) {
  const int n = mesh_.numPoints();
  front_.reserveVertices(n);
  gatherStamp_.assign(static_cast<size_t>(n), 0);
  evalStamp_.assign(static_cast<size_t>(n), 0);
  freeSlot_.assign(static_cast<size_t>(n), -1);

  BBox bounds;
  for (const Vec2& p : mesh_.points) bounds.extend(p);
  const Vec2 reference = bounds.empty() ? Vec2(0, 0) : bounds.center();

  std::vector<std::uint64_t> segmentKeys;
  segmentKeys.reserve(mesh_.segments.size());
  for (const Segment& s : mesh_.segments) segmentKeys.push_back(undirectedEdgeKey(s.a, s.b));
  std::sort(segmentKeys.begin(), segmentKeys.end());

  // The front must be closed loops: every node as many edges out as in, no edge twice.
  std::vector<int> balance(static_cast<size_t>(n), 0);
  std::vector<std::uint64_t> keys;
  keys.reserve(edges.size() + obstacles.size());
  // Obstacles first, so that they hold the front ids 0 .. obstacles_ - 1.
  for (const auto& [a, b] : obstacles) {
    if (a < 0 || b < 0 || a >= n || b >= n || a == b) {
      if (!pendingError_)
        pendingError_ =
            operationError(OperationError::Kind::InvalidFront,
                           "obstacle {0}->{1} names no valid vertex pair", Vec2(0, 0), {a, b});
      continue;
    }
    if (insideWall(mesh_.point(a)) && insideWall(mesh_.point(b)) && !pendingError_)
      pendingError_ = operationError(OperationError::Kind::InvalidFront,
                                     "obstacle {0}->{1} lies inside the wall",
                                     0.5 * (mesh_.point(a) + mesh_.point(b)), {a, b});
    keys.push_back(directedEdgeKey(a, b));
    front_.park(addFrontEdge(a, b, 0));
    ++obstacles_;
  }
  double shortest = std::numeric_limits<double>::infinity();
  for (const SeedEdge& seed : edges) {
    const auto [a, b] = seed.edge;
    if (a < 0 || b < 0 || a >= n || b >= n || a == b) {
      if (!pendingError_)
        pendingError_ =
            operationError(OperationError::Kind::InvalidFront,
                           "front edge {0}->{1} names no valid vertex pair", Vec2(0, 0), {a, b});
      continue;
    }
    ++balance[static_cast<size_t>(a)];
    --balance[static_cast<size_t>(b)];
    keys.push_back(directedEdgeKey(a, b));
    totalArea_ += 0.5 * cross(reference, mesh_.point(a), mesh_.point(b));
    shortest = std::min(shortest, (mesh_.point(b) - mesh_.point(a)).norm());
    const int e = addFrontEdge(a, b, seed.tag);
    const bool onSegment =
        std::binary_search(segmentKeys.begin(), segmentKeys.end(), undirectedEdgeKey(a, b));
    front_.setSides(e, -1, -1, onSegment);
  }
  std::sort(keys.begin(), keys.end());
  for (size_t i = 1; i < keys.size() && !pendingError_; ++i)
    if (keys[i] == keys[i - 1]) {
      const int a = static_cast<int>(keys[i] >> 32), b = static_cast<int>(keys[i] & 0xffffffffu);
      pendingError_ =
          operationError(OperationError::Kind::InvalidFront, "front edge {0}->{1} appears twice",
                         0.5 * (mesh_.point(a) + mesh_.point(b)), {a, b});
    }
  for (int v = 0; v < n && !pendingError_ && !walled_; ++v)
    if (balance[static_cast<size_t>(v)] != 0)
      pendingError_ = operationError(OperationError::Kind::InvalidFront,
                                     "the front is not closed at vertex {0}: " +
                                         std::to_string(balance[static_cast<size_t>(v)]) +
                                         " more outgoing than incoming edges",
                                     mesh_.point(v), {v});
  if (const std::string problem = frontOptionsProblem(options_); !problem.empty())
    pendingError_ = operationError(OperationError::Kind::InvalidOptions,
                                   "invalid front options: " + problem, reference);
  if (walled_) {
    // What a walled run can mesh lies in the wall box, wherever the front starts in it (a seed
    // triangle grows out to fill the box).
    totalArea_ = wallBox_.empty() ? 0.0 : wallBox_.size().x() * wallBox_.size().y();
  } else if (!pendingError_ && !edges.empty() && !(totalArea_ > 0))
    pendingError_ = operationError(
        OperationError::Kind::InvalidFront,
        "the front encloses no area (its loops must run with the region on their left)", reference);

  for (int v : freeVertices) {
    if (v < 0 || v >= n || front_.firstOut(v) >= 0 || freeSlot_[static_cast<size_t>(v)] >= 0)
      continue;
    const int slot = static_cast<int>(freeVertices_.size());
    freeVertices_.push_back(v);
    freeSlot_[static_cast<size_t>(v)] = slot;
    index_->insert(freeItem(slot), BBox{mesh_.point(v), mesh_.point(v)});
    ++freeLeft_;
  }

  // A safety net against bugs only: the apex clamp keeps new edges above a fixed fraction of
  // min(size, shortest edge), which bounds the number of triangles the region can hold.
  double hMin =
      std::min(size_->minSize(walled_ ? wallBox_ : bounds), shortest) * options_.minApexRatio;
  if (!(hMin > 0)) hMin = std::numeric_limits<double>::min();
  const double bound = 16.0 * totalArea_ / (kEquilateralAreaFactor * hMin * hMin) +
                       4.0 * static_cast<double>(edges.size() + freeVertices_.size()) + 1024.0;
  maxSteps_ = bound < 4e18 ? static_cast<std::int64_t>(bound) : std::int64_t{4000000000000000000};

  // Reserve the whole mesh up front when the size is (nearly) uniform, so that the arrays do not
  // grow by doubling (peak memory per triangle).
  const double hLow = size_->minSize(bounds), hHigh = size_->maxSize();
  if (!walled_ && hLow > 0 && hHigh <= 1.1 * hLow && totalArea_ > 0) {
    const double expected = totalArea_ / (kEquilateralAreaFactor * hLow * hLow);
    if (expected < 1e9) reserve(static_cast<size_t>(1.05 * expected) + edges.size());
  }
}

void AdvancingFront::reserve(std::size_t triangles) {
  const size_t t = mesh_.triangles.size() + triangles;
  mesh_.triangles.reserve(t);
  mesh_.tags.reserve(t);
  mesh_.neighbours.reserve(t);
  mesh_.constrainedEdges.reserve(t);
  // About one new vertex per two triangles.
  const size_t v = mesh_.points.size() + triangles / 2 + 16;
  mesh_.points.reserve(v);
  gatherStamp_.reserve(v);
  evalStamp_.reserve(v);
  freeSlot_.reserve(v);
  adviseHugePages(mesh_.triangles);
  adviseHugePages(mesh_.tags);
  adviseHugePages(mesh_.neighbours);
  adviseHugePages(mesh_.points);
  adviseHugePages(gatherStamp_);
  adviseHugePages(evalStamp_);
  adviseHugePages(freeSlot_);
}

void AdvancingFront::growVertexArrays() {
  gatherStamp_.push_back(0);
  evalStamp_.push_back(0);
  freeSlot_.push_back(-1);
}

BBox AdvancingFront::edgeBox(int a, int b) const {
  const Vec2& p = mesh_.point(a);
  const Vec2& q = mesh_.point(b);
  return BBox{p.cwiseMin(q), p.cwiseMax(q)};
}

int AdvancingFront::addFrontEdge(int a, int b, int tag) {
  const int e = front_.add(a, b, tag, (mesh_.point(b) - mesh_.point(a)).squaredNorm());
  index_->insert(edgeItem(e), edgeBox(a, b));
  return e;
}

void AdvancingFront::attach(int t, int k, int e) {
  const Front::Edge& edge = front_.edge(e);
  if (edge.triangle >= 0) {
    mesh_.neighbours[static_cast<size_t>(t)][static_cast<size_t>(k)] = edge.triangle;
    mesh_.neighbours[static_cast<size_t>(edge.triangle)][static_cast<size_t>(edge.triangleEdge)] =
        t;
  }
  if (edge.constrained) {
    mesh_.constrainedEdges[static_cast<size_t>(t)] |= static_cast<std::uint8_t>(1u << k);
    // An interior constraint: its other side, still on the front, now has t across it.
    if (const int twin = front_.find(edge.b, edge.a); twin >= 0 && front_.edge(twin).triangle < 0)
      front_.setSides(twin, t, k, true);
  }
}

void AdvancingFront::removeFrontEdge(int e) {
  const Front::Edge& edge = front_.edge(e);
  index_->remove(edgeItem(e), edgeBox(edge.a, edge.b));
  front_.remove(e);
}

std::vector<int> AdvancingFront::freeVertices() const {
  std::vector<int> out;
  for (int v : freeVertices_)
    if (v >= 0) out.push_back(v);
  return out;
}

std::vector<DirectedEdge> AdvancingFront::exposedEdges() const {
  std::vector<DirectedEdge> out;
  for (int e = obstacles_; e < front_.idLimit(); ++e)
    if (const Front::Edge& edge = front_.edge(e); edge.alive) out.emplace_back(edge.a, edge.b);
  return out;
}

double AdvancingFront::progress() const {
  if (!(totalArea_ > 0)) return done() ? 1.0 : 0.0;
  return std::clamp(meshedArea_ / totalArea_, 0.0, 1.0);
}

OperationError AdvancingFront::fail(OperationError::Kind kind, std::string form, int a, int b) {
  failed_ = true;
  return operationError(kind, std::move(form), 0.5 * (mesh_.point(a) + mesh_.point(b)), {a, b});
}

void AdvancingFront::gather(const BBox& box) {
  nearItems_.clear();
  nearNodes_.clear();
  nearEdges_.clear();
  index_->query(box, nearItems_);
  if (++gatherCounter_ == 0) {
    std::fill(gatherStamp_.begin(), gatherStamp_.end(), 0);
    gatherCounter_ = 1;
  }
  auto addNode = [this](int v) {
    std::uint32_t& stamp = gatherStamp_[static_cast<size_t>(v)];
    if (stamp != gatherCounter_) {
      stamp = gatherCounter_;
      nearNodes_.push_back(v);
    }
  };
  for (int item : nearItems_) {
    if (item & 1) {
      const int v = freeVertices_[static_cast<size_t>(item >> 1)];
      if (v >= 0) addNode(v);
    } else {
      const int e = item >> 1;
      nearEdges_.push_back(e);
      const Front::Edge& edge = front_.edge(e);
      addNode(edge.a);
      addNode(edge.b);
    }
  }
}

Verdict AdvancingFront::checkTriangle(int a, int b, int c, const Vec2& C, int base) const {
  const Vec2& A = mesh_.point(a);
  const Vec2& B = mesh_.point(b);
  const double x0 = std::min({A.x(), B.x(), C.x()}), x1 = std::max({A.x(), B.x(), C.x()});
  const double y0 = std::min({A.y(), B.y(), C.y()}), y1 = std::max({A.y(), B.y(), C.y()});
  for (int v : nearNodes_) {
    if (v == a || v == b || v == c) continue;
    const Vec2& p = mesh_.point(v);
    if (p.x() < x0 || p.x() > x1 || p.y() < y0 || p.y() > y1) continue;
    const int s1 = orient2dSign(A, B, p);
    if (s1 < 0) continue;
    const int s2 = orient2dSign(B, C, p);
    if (s2 < 0) continue;
    const int s3 = orient2dSign(C, A, p);
    if (s3 < 0) continue;
    // p is in the closed triangle and is not a corner.
    if (s2 == 0 || s3 == 0) return Verdict::CrossesFront;  // AC or BC runs through a front node
    return Verdict::ContainsNode;
  }
  for (int e : nearEdges_) {
    if (e == base) continue;
    const Front::Edge& edge = front_.edge(e);
    const int u = edge.a, v = edge.b;
    const Vec2& U = mesh_.point(u);
    const Vec2& V = mesh_.point(v);
    if (!boxesOverlap(x0, y0, x1, y1, std::min(U.x(), V.x()), std::min(U.y(), V.y()),
                      std::max(U.x(), V.x()), std::max(U.y(), V.y())))
      continue;
    const bool touchesC = u == c || v == c;
    if (!touchesC && u != a && v != a && segmentsCrossProperly(A, C, U, V))
      return Verdict::CrossesFront;
    if (!touchesC && u != b && v != b && segmentsCrossProperly(B, C, U, V))
      return Verdict::CrossesFront;
  }
  return Verdict::Accepted;
}

Verdict AdvancingFront::checkNewPoint(int a, int b, const Vec2& p, double s, int base) const {
  const Vec2& A = mesh_.point(a);
  const Vec2& B = mesh_.point(b);
  if (orient2dSign(A, B, p) <= 0) return Verdict::Inverted;
  const double node2 = options_.nodeProximity * options_.nodeProximity * s * s;
  for (int v : nearNodes_) {
    if (v == a || v == b) continue;
    if ((mesh_.point(v) - p).squaredNorm() < node2) return Verdict::TooCloseToNode;
  }
  const double edge2 = options_.edgeProximity * options_.edgeProximity * s * s;
  for (int e : nearEdges_) {
    if (e == base) continue;
    const Front::Edge& edge = front_.edge(e);
    if ((edge.a == b && edge.b == a)) continue;  // the base's twin (an interior constraint)
    if (segmentDistance2(p, mesh_.point(edge.a), mesh_.point(edge.b)) < edge2)
      return Verdict::TooCloseToFront;
  }
  return checkTriangle(a, b, -1, p, base);
}

std::optional<AdvancingFront::Apex> AdvancingFront::chooseApex(int base, int a, int b,
                                                               FrontStep* record) {
  const Vec2 A = mesh_.point(a);
  const Vec2 B = mesh_.point(b);
  const Vec2 d = B - A;
  const double length = d.norm();
  const Vec2 mid = 0.5 * (A + B);
  const Vec2 normal(-d.y() / length, d.x() / length);
  double s = 0.0;
  auto place = [&](double h) {
    s = std::clamp(h, options_.minApexRatio * length, options_.maxApexRatio * length);
    return Vec2(mid + normal * std::sqrt(std::max(s * s - 0.25 * length * length, 0.0)));
  };
  double h = size_->size(mid);
  Vec2 opt = place(h);
  const double hAtOpt = size_->size(opt);
  if (std::abs(hAtOpt - h) > 1e-3 * h) opt = place(0.5 * (h + hAtOpt));
  if (record) record->opt = opt;
  // Walled: the box less its empty zones at this step's size. If the ideal triangle leaves it,
  // the edge is exposed.
  BBox zoneBox = wallBox_;
  if (walled_) {
    zoneBox.min += Vec2(wallZone_[0], wallZone_[2]) * s;
    zoneBox.max -= Vec2(wallZone_[1], wallZone_[3]) * s;
    if (!strictlyInside(zoneBox, A) || !strictlyInside(zoneBox, B) ||
        !strictlyInside(zoneBox, opt)) {
      if (record) record->candidates.push_back({-1, opt, Verdict::OutsideWall, 0.0});
      return std::nullopt;
    }
  }

  double radius = options_.ballRadius * s;
  const BBox baseBox{A.cwiseMin(B), A.cwiseMax(B)};
  if (++stepCounter_ == 0) {
    std::fill(evalStamp_.begin(), evalStamp_.end(), 0);
    stepCounter_ = 1;
  }
  for (int attempt = 0; attempt <= options_.maxBallDoublings; ++attempt, radius *= 2) {
    if (record) record->radii.push_back(radius);
    BBox box = baseBox;
    box.extend(BBox{opt.array() - radius, opt.array() + radius});
    gather(box);
    pending_.clear();
    if (attempt == 0) {
      const Verdict verdict = checkNewPoint(a, b, opt, s, base);
      const double score = radiusRatio(A, B, opt);
      if (verdict == Verdict::Accepted) pending_.push_back({-1, score, score, -1});
      if (record) {
        if (!pending_.empty())
          pending_.back().recordIndex = static_cast<int>(record->candidates.size());
        record->candidates.push_back({-1, opt, verdict, score});
      }
    }
    const double radius2 = radius * radius;
    for (int v : nearNodes_) {
      std::uint32_t& evaluated = evalStamp_[static_cast<size_t>(v)];
      if (evaluated == stepCounter_) continue;
      const Vec2& p = mesh_.point(v);
      if ((p - opt).squaredNorm() > radius2) continue;
      evaluated = stepCounter_;
      if (v == a || v == b) {
        if (record) record->candidates.push_back({v, p, Verdict::IsBaseVertex, 0.0});
        continue;
      }
      if (walled_ && !strictlyInside(zoneBox, p)) {
        if (record) record->candidates.push_back({v, p, Verdict::OutsideWall, 0.0});
        continue;
      }
      if (orient2dSign(A, B, p) <= 0) {
        if (record) record->candidates.push_back({v, p, Verdict::Inverted, 0.0});
        continue;
      }
      const double rho = radiusRatio(A, B, p);
      const double score = rho * options_.existingNodeBonus;
      pending_.push_back(
          {v, score, rho, record ? static_cast<int>(record->candidates.size()) : -1});
      if (record) record->candidates.push_back({v, p, Verdict::LowerScore, score});
    }
    std::sort(pending_.begin(), pending_.end(), [](const Scored& x, const Scored& y) {
      return x.score > y.score || (x.score == y.score && x.vertex < y.vertex);
    });
    std::optional<Apex> chosen;
    double chosenRho = 0.0;
    for (const Scored& candidate : pending_) {
      Verdict verdict = Verdict::Accepted;  // the new point was checked above
      const Vec2 p = candidate.vertex < 0 ? opt : mesh_.point(candidate.vertex);
      if (candidate.vertex >= 0) verdict = checkTriangle(a, b, candidate.vertex, p, base);
      if (verdict == Verdict::Accepted) {
        if (chosen) {
          verdict = Verdict::LowerScore;
        } else {
          chosen = Apex{candidate.vertex, p, false};
          chosenRho = candidate.rho;
        }
      }
      if (record) record->candidates[static_cast<size_t>(candidate.recordIndex)].verdict = verdict;
      if (chosen && !record) break;
    }
    // The edge is exposed, and the step's record dropped, like any a walled run cannot advance.
    if (chosen && walled_ && chosenRho < wallMinQuality_) return std::nullopt;
    if (chosen) return chosen;
  }
  if (walled_) return std::nullopt;
  return fallbackApex(base, a, b, record);
}

std::optional<AdvancingFront::Apex> AdvancingFront::fallbackApex(int base, int a, int b,
                                                                 FrontStep* record) {
  const Vec2 A = mesh_.point(a);
  const Vec2 B = mesh_.point(b);
  // Every front node strictly left of AB, in decreasing angle ACB: the first one whose triangle
  // is valid is the constrained-Delaunay apex (a node with a larger angle lies in its
  // circumcircle, and a valid triangle to it would make it visible).
  fallbackNodes_.clear();
  if (++gatherCounter_ == 0) {
    std::fill(gatherStamp_.begin(), gatherStamp_.end(), 0);
    gatherCounter_ = 1;
  }
  auto consider = [&](int v) {
    std::uint32_t& stamp = gatherStamp_[static_cast<size_t>(v)];
    if (stamp == gatherCounter_) return;
    stamp = gatherCounter_;
    if (v != a && v != b && orient2dSign(A, B, mesh_.point(v)) > 0) fallbackNodes_.push_back(v);
  };
  for (int e = 0; e < front_.idLimit(); ++e) {
    const Front::Edge& edge = front_.edge(e);
    if (!edge.alive) continue;
    consider(edge.a);
    consider(edge.b);
  }
  for (int v : freeVertices_)
    if (v >= 0) consider(v);
  std::sort(fallbackNodes_.begin(), fallbackNodes_.end(), [&](int x, int y) {
    const int s = sign(incircle(A, B, mesh_.point(y), mesh_.point(x)));
    return s != 0 ? s > 0 : x < y;
  });
  for (int v : fallbackNodes_) {
    const Vec2& C = mesh_.point(v);
    BBox box{A.cwiseMin(B), A.cwiseMax(B)};
    box.extend(C);
    gather(box);
    const Verdict verdict = checkTriangle(a, b, v, C, base);
    if (record) record->candidates.push_back({v, C, verdict, radiusRatio(A, B, C)});
    if (verdict == Verdict::Accepted) return Apex{v, C, true};
  }
  return std::nullopt;
}

StepEvent AdvancingFront::step() {
  if (pendingError_) {
    failed_ = true;
    OperationError error = std::move(*pendingError_);
    pendingError_.reset();
    return error;
  }
  if (done()) return std::monostate{};
  if (steps_ >= maxSteps_) {
    const int e = front_.popShortest();
    const Front::Edge& edge = front_.edge(e);
    return fail(OperationError::Kind::Stalled,
                "the front stalled after " + std::to_string(steps_) + " steps at edge {0}->{1}",
                edge.a, edge.b);
  }

  // A walled run parks the edges it cannot advance and goes on with the next one.
  int base = -1;
  FrontStep record;
  std::optional<Apex> apex;
  for (;;) {
    base = front_.popShortest();
    if (base < 0) return std::monostate{};  // only exposed edges were left
    const Front::Edge& edge = front_.edge(base);
    if (walled_ && !(insideWall(mesh_.point(edge.a)) && insideWall(mesh_.point(edge.b)))) {
      front_.park(base);
      continue;
    }
    record.step = steps_;
    record.base = {edge.a, edge.b};
    apex = chooseApex(base, edge.a, edge.b, recording_ ? &record : nullptr);
    if (apex) break;
    if (!walled_) {
      front_.requeue(base, (mesh_.point(edge.b) - mesh_.point(edge.a)).squaredNorm());
      return fail(OperationError::Kind::NoValidTriangle,
                  "no valid triangle on front edge {0}->{1}: the front is broken (crossing "
                  "edges, or a node on an edge)",
                  edge.a, edge.b);
    }
    front_.park(base);
    if (recording_) record = FrontStep{};
  }
  const Front::Edge baseEdge = front_.edge(base);
  const int a = baseEdge.a, b = baseEdge.b;

  int c = apex->vertex;
  const bool isNew = c < 0;
  if (isNew) {
    c = mesh_.addPoint(apex->position);
    growVertexArrays();
  } else if (const int slot = freeSlot_[static_cast<size_t>(c)]; slot >= 0) {
    index_->remove(freeItem(slot), BBox{mesh_.point(c), mesh_.point(c)});
    freeVertices_[static_cast<size_t>(slot)] = -1;
    freeSlot_[static_cast<size_t>(c)] = -1;
    --freeLeft_;
  }
  const int triangle = mesh_.addTriangle(a, b, c, baseEdge.tag);
  mesh_.neighbours.push_back({-1, -1, -1});
  mesh_.constrainedEdges.push_back(0);
  meshedArea_ += 0.5 * cross(mesh_.point(a), mesh_.point(b), mesh_.point(c));

  // Triangle (a, b, c): edge 2 is the base, edge 1 joins c and a, edge 0 joins b and c.
  attach(triangle, 2, base);
  removeFrontEdge(base);
  if (recording_) record.removed.push_back({a, b});
  const struct { int from, to, k; } sides[2] = {{a, c, 1}, {c, b, 0}};
  for (const auto& side : sides) {
    if (const int twin = front_.find(side.to, side.from); twin >= 0) {
      attach(triangle, side.k, twin);
      removeFrontEdge(twin);
      if (recording_) record.removed.push_back({side.to, side.from});
    } else {
      front_.setSides(addFrontEdge(side.from, side.to, baseEdge.tag), triangle, side.k, false);
      if (recording_) record.added.push_back({side.from, side.to});
    }
  }
  ++steps_;
  if (apex->fallback) ++fallbackSteps_;

  record.chosen = c;
  record.apex = mesh_.point(c);
  record.newVertex = isNew;
  record.fallback = apex->fallback;
  record.triangle = {a, b, c};
  record.triangleId = triangle;
  record.frontSize = front_.size();

  if (walled_) return record;
  if (meshedArea_ > totalArea_ * (1.0 + 1e-9) + std::numeric_limits<double>::min())
    return fail(OperationError::Kind::AreaOverrun,
                "the mesh covers more area than the front enclosed at edge {0}->{1}: the front is "
                "broken",
                a, b);
  if (front_.empty()) {
    if (freeLeft_ > 0) {
      const int v = freeVertices().front();
      failed_ = true;
      return operationError(OperationError::Kind::VertexOutside,
                            "isolated vertex {0} lies outside the region", mesh_.point(v), {v});
    }
  }
  return record;
}

}  // namespace fm
