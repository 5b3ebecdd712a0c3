#include "core/domain/simplify.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/domain/loops.h"
#include "core/domain/segment_quadtree.h"
#include "core/geometry/predicates.h"
#include "core/geometry/vec2.h"

namespace fm {

namespace {

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double cornerDegrees(const Vec2& prev, const Vec2& v, const Vec2& next) {
  const Vec2 u = prev - v, w = next - v;
  return std::atan2(std::abs(u.x() * w.y() - u.y() * w.x()), u.dot(w)) * 180.0 / M_PI;
}

// One chain being simplified: the chain, and the positions (into chain.vertices) it keeps.
struct Work {
  const SegmentChain* chain = nullptr;
  std::vector<int> kept;  // increasing; for a closed chain the span after the last wraps to kept[0]
  int size() const { return static_cast<int>(chain->vertices.size()); }
};

class Simplifier {
 public:
  Simplifier(const Domain& domain, const SimplifyOptions& options)
      : d_(domain), options_(options), chains_(extractChains(domain)) {}

  SimplifyResult run() {
    std::vector<bool> selected(chains_.size(), options_.chains.empty());
    for (int c : options_.chains)
      if (c >= 0 && c < static_cast<int>(chains_.size())) selected[static_cast<size_t>(c)] = true;
    onChain_.assign(d_.segments.size(), false);
    for (size_t c = 0; c < chains_.size(); ++c) {
      if (!selected[c] || !(options_.tolerance > 0)) continue;
      Work w{&chains_[c], {}};
      simplifyChain(w);
      for (int s : chains_[c].segments) onChain_[static_cast<size_t>(s)] = true;
      work_.push_back(std::move(w));
    }
    SimplifyResult result;
    while (const int restored = restoreAtCrossings()) result.restoredForCrossings += restored;
    result.domain = assemble(result);
    return result;
  }

 private:
  const Vec2& at(const Work& w, int i) const {
    return d_.point(w.chain->vertices[static_cast<size_t>(i % w.size())]);
  }

  // A vertex the simplification must keep, whatever its distance.
  bool fixed(const Work& w, int i) const {
    const SegmentChain& chain = *w.chain;
    const int m = w.size();
    if (!chain.closed && (i == 0 || i == m - 1)) return true;
    const int v = chain.vertices[static_cast<size_t>(i)];
    const DomainVertex& vertex = d_.vertices[static_cast<size_t>(v)];
    const int before = chain.segments[static_cast<size_t>((i + m - 1) % m)];
    const int after = chain.segments[static_cast<size_t>(i % m)];
    if (d_.segments[static_cast<size_t>(before)].marker !=
        d_.segments[static_cast<size_t>(after)].marker)
      return true;
    if (vertex.targetSize > 0) return true;
    return options_.keepAngle > 0 &&
           cornerDegrees(at(w, i + m - 1), at(w, i), at(w, i + 1)) < options_.keepAngle;
  }

  void simplifyChain(Work& w) {
    const int m = w.size();
    std::vector<int> anchors;
    for (int i = 0; i < m; ++i)
      if (fixed(w, i)) anchors.push_back(i);
    const bool closed = w.chain->closed;
    // A closed loop a branch vertex hangs from starts there (extractChains), so that vertex is an
    // anchor; a loop with none is cut at its first vertex and the vertex farthest from it.
    if (closed && anchors.empty()) {
      int far = 0;
      for (int i = 1; i < m; ++i)
        if ((at(w, i) - at(w, 0)).squaredNorm() > (at(w, far) - at(w, 0)).squaredNorm()) far = i;
      anchors = {0};
      if (far != 0) anchors.push_back(far);
    }
    std::vector<bool> keep(static_cast<size_t>(m), false);
    for (int a : anchors) keep[static_cast<size_t>(a)] = true;
    const int spans =
        closed ? static_cast<int>(anchors.size()) : static_cast<int>(anchors.size()) - 1;
    for (int k = 0; k < spans; ++k) {
      const int from = anchors[static_cast<size_t>(k)];
      int to = anchors[static_cast<size_t>((k + 1) % anchors.size())];
      if (to <= from) to += m;
      douglasPeucker(w, from, to, keep);
    }
    for (int i = 0; i < m; ++i)
      if (keep[static_cast<size_t>(i)]) w.kept.push_back(i);
    // A closed loop keeps a triangle: add the vertex farthest from the chord of the kept two.
    while (closed && static_cast<int>(w.kept.size()) < std::min(3, m)) {
      const Vec2 a = at(w, w.kept.front()), b = at(w, w.kept.back());
      int best = -1;
      double bestDistance = -1;
      for (int i = 0; i < m; ++i) {
        if (keep[static_cast<size_t>(i)]) continue;
        const double dist = distanceToSegment(at(w, i), a, b);
        if (dist > bestDistance) {
          bestDistance = dist;
          best = i;
        }
      }
      keep[static_cast<size_t>(best)] = true;
      w.kept.insert(std::lower_bound(w.kept.begin(), w.kept.end(), best), best);
    }
  }

  // Positions from..to (to may pass m, wrapping) with both ends kept.
  void douglasPeucker(const Work& w, int from, int to, std::vector<bool>& keep) const {
    if (to - from < 2) return;
    const int far = farthest(w, from, to);
    if (distanceToSegment(at(w, far), at(w, from), at(w, to)) <= options_.tolerance) return;
    keep[static_cast<size_t>(far % w.size())] = true;
    douglasPeucker(w, from, far, keep);
    douglasPeucker(w, far, to, keep);
  }

  int farthest(const Work& w, int from, int to) const {
    int best = from + 1;
    double bestDistance = -1;
    for (int i = from + 1; i < to; ++i) {
      const double dist = distanceToSegment(at(w, i), at(w, from), at(w, to));
      if (dist > bestDistance) {
        bestDistance = dist;
        best = i;
      }
    }
    return best;
  }

  // The segments after simplification: every segment off the simplified chains, and each span
  // between two kept positions of a chain. span: (work index, k) for the span after kept[k].
  struct NewSegment {
    int a, b;
    int work = -1, k = -1;
  };
  std::vector<NewSegment> currentSegments() const {
    std::vector<NewSegment> out;
    for (size_t s = 0; s < d_.segments.size(); ++s)
      if (!onChain_[s]) out.push_back({d_.segments[s].a, d_.segments[s].b});
    for (size_t wi = 0; wi < work_.size(); ++wi) {
      const Work& w = work_[wi];
      const int spans = static_cast<int>(w.kept.size()) - (w.chain->closed ? 0 : 1);
      for (int k = 0; k < spans; ++k) {
        const int i = w.kept[static_cast<size_t>(k)];
        const int j = w.kept[static_cast<size_t>((k + 1) % w.kept.size())];
        out.push_back({w.chain->vertices[static_cast<size_t>(i)],
                       w.chain->vertices[static_cast<size_t>(j)], static_cast<int>(wi), k});
      }
    }
    return out;
  }

  // Puts back the farthest vertex of every simplified span that crosses or touches another
  // segment; returns how many came back.
  int restoreAtCrossings() {
    const std::vector<NewSegment> segments = currentSegments();
    std::vector<SegmentQuadtree::Ends> ends;
    ends.reserve(segments.size());
    for (const NewSegment& s : segments) ends.emplace_back(d_.point(s.a), d_.point(s.b));
    const SegmentQuadtree tree(std::move(ends));
    std::set<std::pair<int, int>> conflicted;  // (work, k)
    for (const auto& [i, j] : tree.candidatePairs()) {
      const NewSegment &s = segments[static_cast<size_t>(i)], &t = segments[static_cast<size_t>(j)];
      if (s.work < 0 && t.work < 0) continue;  // both as given
      if (!meetWrongly(s, t)) continue;
      for (const NewSegment* u : {&s, &t})
        if (u->work >= 0 && spanLength(*u) > 1) conflicted.insert({u->work, u->k});
    }
    // A shortcut must not sweep over anything: no kept vertex, hole or region point may lie
    // between a span's chord and the stretch it replaces, or a loop would change sides.
    std::vector<Vec2> points = d_.holes;
    for (const Region& r : d_.regions) points.push_back(r.point);
    for (const NewSegment& s : segments)
      for (int v : {s.a, s.b}) points.push_back(d_.point(v));
    std::sort(points.begin(), points.end(), lexLess);
    points.erase(std::unique(points.begin(), points.end()), points.end());
    for (const NewSegment& s : segments) {
      if (s.work < 0 || spanLength(s) < 2 || conflicted.count({s.work, s.k})) continue;
      if (sweepsOver(s, points)) conflicted.insert({s.work, s.k});
    }
    int restored = 0;
    // From the back of each chain's kept list, so that the indices of earlier spans hold.
    for (auto it = conflicted.rbegin(); it != conflicted.rend(); ++it) {
      Work& w = work_[static_cast<size_t>(it->first)];
      const int from = w.kept[static_cast<size_t>(it->second)];
      int to = w.kept[static_cast<size_t>((it->second + 1) % w.kept.size())];
      if (to <= from) to += w.size();
      const int far = farthest(w, from, to) % w.size();
      w.kept.insert(std::lower_bound(w.kept.begin(), w.kept.end(), far), far);
      ++restored;
    }
    return restored;
  }

  // True if a point other than the span's ends lies inside the polygon of its stretch and chord.
  bool sweepsOver(const NewSegment& s, const std::vector<Vec2>& sortedPoints) const {
    const Work& w = work_[static_cast<size_t>(s.work)];
    const int from = w.kept[static_cast<size_t>(s.k)];
    const int to = from + spanLength(s);
    std::vector<Vec2> polygon;
    BBox box;
    for (int i = from; i <= to; ++i) {
      polygon.push_back(at(w, i));
      box.extend(polygon.back());
    }
    const Vec2 &a = polygon.front(), &b = polygon.back();
    auto it = std::lower_bound(sortedPoints.begin(), sortedPoints.end(), box.min, lexLess);
    for (; it != sortedPoints.end() && it->x() <= box.max.x(); ++it) {
      const Vec2& p = *it;
      if (p.y() < box.min.y() || p.y() > box.max.y() || p == a || p == b) continue;
      if (pointOnSegment(a, b, p) || insidePolygon(polygon, p)) return true;
    }
    return false;
  }

  int spanLength(const NewSegment& s) const {
    const Work& w = work_[static_cast<size_t>(s.work)];
    const int from = w.kept[static_cast<size_t>(s.k)];
    int to = w.kept[static_cast<size_t>((s.k + 1) % w.kept.size())];
    if (to <= from) to += w.size();
    return to - from;
  }

  // Two segments meet wrongly when they share a point that is not a common end, or overlap.
  bool meetWrongly(const NewSegment& s, const NewSegment& t) const {
    const Vec2 &a = d_.point(s.a), &b = d_.point(s.b), &c = d_.point(t.a), &e = d_.point(t.b);
    const SegmentRelation relation = classifySegments(a, b, c, e);
    if (relation == SegmentRelation::Disjoint) return false;
    const int shared = (s.a == t.a || s.a == t.b) + (s.b == t.a || s.b == t.b);
    if (shared == 0) return true;
    if (shared == 2) return true;  // two segments between the same vertices
    return relation == SegmentRelation::CollinearOverlap;
  }

  Domain assemble(SimplifyResult& result) const {
    std::vector<bool> removed(d_.vertices.size(), false);
    for (const Work& w : work_) {
      std::vector<bool> kept(static_cast<size_t>(w.size()), false);
      for (int i : w.kept) kept[static_cast<size_t>(i)] = true;
      int lost = 0;
      for (int i = 0; i < w.size(); ++i)
        if (!kept[static_cast<size_t>(i)]) {
          removed[static_cast<size_t>(w.chain->vertices[static_cast<size_t>(i)])] = true;
          ++lost;
        }
      result.removedVertices += lost;
      result.simplifiedChains += lost > 0;
    }
    Domain out;
    out.idBase = d_.idBase;
    out.holes = d_.holes;
    out.regions = d_.regions;
    std::vector<int> newId(d_.vertices.size(), -1);
    for (size_t v = 0; v < d_.vertices.size(); ++v)
      if (!removed[v]) {
        newId[v] = static_cast<int>(out.vertices.size());
        out.vertices.push_back(d_.vertices[v]);
      }
    // Segments in the order of the first input segment each one replaces.
    std::vector<std::pair<int, Segment>> ordered;
    for (size_t s = 0; s < d_.segments.size(); ++s)
      if (!onChain_[s]) {
        const Segment& g = d_.segments[s];
        ordered.push_back(
            {static_cast<int>(s),
             {newId[static_cast<size_t>(g.a)], newId[static_cast<size_t>(g.b)], g.marker}});
      }
    for (const Work& w : work_) {
      const int spans = static_cast<int>(w.kept.size()) - (w.chain->closed ? 0 : 1);
      for (int k = 0; k < spans; ++k) {
        const int i = w.kept[static_cast<size_t>(k)];
        const int j = w.kept[static_cast<size_t>((k + 1) % w.kept.size())];
        const int first = w.chain->segments[static_cast<size_t>(i)];
        const Segment& g = d_.segments[static_cast<size_t>(first)];
        int a = newId[static_cast<size_t>(w.chain->vertices[static_cast<size_t>(i)])];
        int b = newId[static_cast<size_t>(w.chain->vertices[static_cast<size_t>(j)])];
        if (g.a != w.chain->vertices[static_cast<size_t>(i)]) std::swap(a, b);  // its direction
        ordered.push_back({first, {a, b, g.marker}});
      }
    }
    std::sort(ordered.begin(), ordered.end(),
              [](const auto& p, const auto& q) { return p.first < q.first; });
    for (const auto& [s, g] : ordered) out.segments.push_back(g);
    return out;
  }

  const Domain& d_;
  SimplifyOptions options_;
  std::vector<SegmentChain> chains_;
  std::vector<bool> onChain_;  // per input segment: on a chain being simplified
  std::vector<Work> work_;
};

}  // namespace

SimplifyResult simplifyDomain(const Domain& domain, const SimplifyOptions& options) {
  return Simplifier(domain, options).run();
}

}  // namespace fm
