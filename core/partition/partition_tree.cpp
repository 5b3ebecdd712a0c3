#include "core/partition/partition_tree.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace fm {

namespace {

constexpr double kEquilateralAreaFactor = 0.4330127018922193;  // sqrt(3) / 4
constexpr int kMaxDepth = 40;
constexpr int kCutSamples = 16;  // along a cut, to average h over it

bool strictlyInside(const BBox& box, const Vec2& p) {
  return p.x() > box.min.x() && p.x() < box.max.x() && p.y() > box.min.y() && p.y() < box.max.y();
}

// Liang-Barsky: the parameter range [t0, t1] of a + t (b - a) inside the closed box; empty when
// t0 > t1.
std::pair<double, double> clip(const Vec2& a, const Vec2& b, const BBox& box) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  auto side = [&](double p, double q) {
    if (p == 0) {
      if (q < 0) t0 = 2.0, t1 = -1.0;  // parallel to this side and outside it
      return;
    }
    const double r = q / p;
    if (p < 0)
      t0 = std::max(t0, r);
    else
      t1 = std::min(t1, r);
  };
  side(-d.x(), a.x() - box.min.x());
  side(d.x(), box.max.x() - a.x());
  side(-d.y(), a.y() - box.min.y());
  side(d.y(), box.max.y() - a.y());
  return {t0, t1};
}

// 1 / h^2 over the region, piecewise constant on cells that are split until the size varies
// little across each (a uniform field is one cell; a graded one is fine where it is graded).
class DensityMap {
 public:
  DensityMap(const BBox& box, const SizeField& size, const Domain& domain,
             const DomainTopology& topology) {
    std::deque<BBox> queue{box};
    while (!queue.empty()) {
      const BBox cell = queue.front();
      queue.pop_front();
      const Vec2 c = cell.center();
      double lo = std::numeric_limits<double>::infinity(), hi = 0.0, sum = 0.0;
      int count = 0;
      for (const Vec2& p : {cell.min, Vec2(cell.max.x(), cell.min.y()),
                            Vec2(cell.min.x(), cell.max.y()), cell.max, c}) {
        const double h = size.size(p);
        if (!(h > 0) || !std::isfinite(h)) continue;
        lo = std::min(lo, h);
        hi = std::max(hi, h);
        sum += 1.0 / (h * h);
        ++count;
      }
      const double side = std::max(cell.size().x(), cell.size().y());
      if (count > 0 && hi > kMaxSizeRatio * lo && side > lo &&
          cells_.size() + queue.size() + 4 <= kMaxCells) {
        for (int q = 0; q < 4; ++q) {
          BBox child;
          child.min = Vec2(q & 1 ? c.x() : cell.min.x(), q & 2 ? c.y() : cell.min.y());
          child.max = Vec2(q & 1 ? cell.max.x() : c.x(), q & 2 ? cell.max.y() : c.y());
          queue.push_back(child);
        }
        continue;
      }
      // One cell for the whole box: its inside share does not matter.
      const bool inside =
          cells_.empty() && queue.empty() ? true : insideRegion(domain, topology, c);
      cells_.push_back({cell, count > 0 ? sum / count : 0.0, inside});
    }
  }

  // The mean of 1 / h^2 over the part of the box inside the region (by cell centres; over the
  // whole box when no inside cell meets it).
  double mean(const BBox& box) const {
    double weight[2] = {0, 0}, sum[2] = {0, 0};
    for (const Cell& cell : cells_) {
      const double w =
          std::min(box.max.x(), cell.box.max.x()) - std::max(box.min.x(), cell.box.min.x());
      const double h =
          std::min(box.max.y(), cell.box.max.y()) - std::max(box.min.y(), cell.box.min.y());
      if (!(w > 0) || !(h > 0)) continue;
      for (int k = 0; k < (cell.inside ? 2 : 1); ++k) {
        weight[k] += w * h;
        sum[k] += w * h * cell.density;
      }
    }
    if (weight[1] > 0) return sum[1] / weight[1];
    return weight[0] > 0 ? sum[0] / weight[0] : 0.0;
  }

 private:
  static constexpr double kMaxSizeRatio = 1.5;
  static constexpr size_t kMaxCells = 4096;
  struct Cell {
    BBox box;
    double density;
    bool inside;
  };
  std::vector<Cell> cells_;
};

double meanSizeAlong(const SizeField& size, const Vec2& a, const Vec2& b) {
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i < kCutSamples; ++i) {
    const double h = size.size(a + (i + 0.5) / kCutSamples * (b - a));
    if (h > 0 && std::isfinite(h)) {
      sum += h;
      ++count;
    }
  }
  return count > 0 ? sum / count : 0.0;
}

}  // namespace

double regionAreaInBox(const Domain& domain, const DomainTopology& topology, const BBox& box) {
  if (box.empty()) return 0.0;
  // area = the integral of (x - x0) dy around the boundary of region-and-box: the region's
  // boundary clipped to the box, plus the box's right side (x = x1) where it lies in the region.
  // The left side adds nothing (x = x0), the top and bottom neither (dy = 0).
  const double x0 = box.min.x(), x1 = box.max.x();
  double area = 0.0;
  struct Crossing {
    double y;
    int sign;
  };
  std::vector<Crossing> crossings;  // of the line x = x1: the winding number below each point
  for (const DomainTopology::BoundaryEdge& be : topology.boundaryEdges) {
    const Vec2& a = domain.point(be.edge.first);
    const Vec2& b = domain.point(be.edge.second);
    const auto [t0, t1] = clip(a, b, box);
    if (t0 < t1) {
      const Vec2 p = a + t0 * (b - a), q = a + t1 * (b - a);
      area += (0.5 * (p.x() + q.x()) - x0) * (q.y() - p.y());
    }
    if ((a.x() < x1) != (b.x() < x1))
      crossings.push_back(
          {a.y() + (x1 - a.x()) * (b.y() - a.y()) / (b.x() - a.x()), a.x() < x1 ? 1 : -1});
  }
  std::sort(crossings.begin(), crossings.end(),
            [](const Crossing& p, const Crossing& q) { return p.y < q.y; });
  // A point (x1, y) has winding number the sum of the signs of the crossings below it (a
  // counter-clockwise loop crosses the line left to right below its inside).
  int winding = 0;
  double inside = 0.0, previous = -std::numeric_limits<double>::infinity();
  for (const Crossing& c : crossings) {
    if (winding > 0)
      inside += std::max(0.0, std::min(c.y, box.max.y()) - std::max(previous, box.min.y()));
    winding += c.sign;
    previous = c.y;
  }
  return area + (x1 - x0) * inside;
}

bool insideRegion(const Domain& domain, const DomainTopology& topology, const Vec2& p) {
  int winding = 0;
  for (const DomainTopology::BoundaryEdge& be : topology.boundaryEdges) {
    const Vec2& a = domain.point(be.edge.first);
    const Vec2& b = domain.point(be.edge.second);
    if ((a.x() < p.x()) == (b.x() < p.x())) continue;
    const double y = a.y() + (p.x() - a.x()) * (b.y() - a.y()) / (b.x() - a.x());
    if (y < p.y()) winding += a.x() < p.x() ? 1 : -1;
  }
  return winding > 0;
}

std::vector<int> PartitionTree::leavesInOrder() const {
  std::vector<int> out, stack;
  if (nodes.empty()) return out;
  stack.push_back(1);
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    const PartitionNode& n = node(id);
    if (n.leaf()) {
      out.push_back(id);
    } else {
      stack.push_back(n.children[1]);
      stack.push_back(n.children[0]);
    }
  }
  return out;
}

int PartitionTree::leafCount() const {
  return static_cast<int>(
      std::count_if(nodes.begin(), nodes.end(), [](const PartitionNode& n) { return n.leaf(); }));
}

int PartitionTree::maxDepth() const {
  int depth = 0;
  for (const PartitionNode& n : nodes) depth = std::max(depth, n.depth);
  return depth;
}

namespace {

// The front nodes: the ends of the front edges and the isolated vertices.
std::vector<Vec2> frontNodes(const Domain& domain, const DomainTopology& topology) {
  std::vector<char> onFront(domain.vertices.size(), 0);
  for (const DomainTopology::BoundaryEdge& be : topology.boundaryEdges) {
    onFront[static_cast<size_t>(be.edge.first)] = 1;
    onFront[static_cast<size_t>(be.edge.second)] = 1;
  }
  for (int v : topology.isolatedVertices) onFront[static_cast<size_t>(v)] = 1;
  std::vector<Vec2> nodes;
  for (size_t v = 0; v < onFront.size(); ++v)
    if (onFront[v]) nodes.push_back(domain.vertices[v].position);
  return nodes;
}

// A node still to be cut, with the front nodes inside its box.
struct PendingNode {
  int id;
  std::vector<Vec2> frontNodes;
};

// Cuts node id across `axis` between two of its front nodes (the median, kept off the box's
// outer quarters) and queues its two children with their front nodes.
void splitNode(PartitionTree& tree, int id, int axis, std::vector<Vec2>& nodesIn,
               const SizeField& size, const PartitionOptions& options,
               std::deque<PendingNode>& queue) {
  const BBox box = tree.node(id).box;
  const int depth = tree.node(id).depth;
  const double lo = box.min[axis], hi = box.max[axis], extent = hi - lo;
  double cut = 0.5 * (lo + hi);
  if (nodesIn.size() >= 2) {
    const size_t m = nodesIn.size() / 2;
    auto less = [axis](const Vec2& p, const Vec2& q) { return p[axis] < q[axis]; };
    std::nth_element(nodesIn.begin(), nodesIn.begin() + static_cast<std::ptrdiff_t>(m),
                     nodesIn.end(), less);
    const double upper = nodesIn[m][axis];
    const double lower = (*std::max_element(
        nodesIn.begin(), nodesIn.begin() + static_cast<std::ptrdiff_t>(m), less))[axis];
    cut = 0.5 * (lower + upper);  // between two nodes, on none of them
  }
  cut = std::clamp(cut, lo + 0.25 * extent, hi - 0.25 * extent);
  PartitionNode& parent = tree.node(id);
  parent.axis = axis;
  parent.cut = cut;
  Vec2 from = box.min, to = box.max;
  from[axis] = cut;
  to[axis] = cut;
  parent.zoneWidth = options.emptyZone * meanSizeAlong(size, from, to);
  const std::array<double, 4> parentZone = parent.zone;
  std::array<PartitionNode, 2> children;
  for (int side = 0; side < 2; ++side) {
    PartitionNode& c = children[static_cast<size_t>(side)];
    c.id = tree.size() + 1 + side;
    c.parent = id;
    c.depth = depth + 1;
    c.box = box;
    c.zone = parentZone;
    if (side == 0) {
      c.box.max[axis] = cut;
      c.zone[static_cast<size_t>(2 * axis + 1)] = options.emptyZone;
    } else {
      c.box.min[axis] = cut;
      c.zone[static_cast<size_t>(2 * axis)] = options.emptyZone;
    }
  }
  std::array<std::vector<Vec2>, 2> split;
  for (const Vec2& p : nodesIn) split[p[axis] < cut ? 0 : 1].push_back(p);
  tree.node(id).children = {children[0].id, children[1].id};
  for (int side = 0; side < 2; ++side) {
    tree.nodes.push_back(children[static_cast<size_t>(side)]);
    queue.push_back(PendingNode{children[static_cast<size_t>(side)].id,
                                std::move(split[static_cast<size_t>(side)])});
  }
}

// Each node's wall: its box less its empty zones, each as wide as the zone's share of the size
// along that side.
void placeWalls(PartitionTree& tree, const SizeField& size) {
  for (PartitionNode& n : tree.nodes) {
    const Vec2 lo = n.box.min, hi = n.box.max;
    n.wall = n.box;
    if (n.zone[0] > 0) n.wall.min.x() += n.zone[0] * meanSizeAlong(size, lo, Vec2(lo.x(), hi.y()));
    if (n.zone[1] > 0) n.wall.max.x() -= n.zone[1] * meanSizeAlong(size, Vec2(hi.x(), lo.y()), hi);
    if (n.zone[2] > 0) n.wall.min.y() += n.zone[2] * meanSizeAlong(size, lo, Vec2(hi.x(), lo.y()));
    if (n.zone[3] > 0) n.wall.max.y() -= n.zone[3] * meanSizeAlong(size, Vec2(lo.x(), hi.y()), hi);
  }
}

// Each node's height above its deepest leaf. Breadth-first ids: children come after parents.
void computeHeights(PartitionTree& tree) {
  for (int id = tree.size(); id >= 1; --id) {
    PartitionNode& n = tree.node(id);
    n.height = n.leaf()
                   ? 0
                   : 1 + std::max(tree.node(n.children[0]).height, tree.node(n.children[1]).height);
  }
}

// Each front edge and free vertex goes to the deepest node whose box holds it; an inner node's
// own edges cross into its descendants' boxes, obstacles there.
void assignEdges(PartitionTree& tree, const Domain& domain, const DomainTopology& topology) {
  auto owner = [&tree](const Vec2& a, const Vec2& b) {
    int id = 1;
    for (;;) {
      const PartitionNode& n = tree.node(id);
      if (n.leaf()) return id;
      int next = -1;
      for (int c : n.children)
        if (strictlyInside(tree.node(c).box, a) && strictlyInside(tree.node(c).box, b)) next = c;
      if (next < 0) return id;
      id = next;
    }
  };
  for (const DomainTopology::BoundaryEdge& be : topology.boundaryEdges)
    tree.node(owner(domain.point(be.edge.first), domain.point(be.edge.second)))
        .edges.push_back(be.edge);
  for (int v : topology.isolatedVertices)
    tree.node(owner(domain.point(v), domain.point(v))).freeVertices.push_back(v);

  // A descendant is visited only when its parent's box meets the edge.
  std::vector<int> stack;
  for (int id = 1; id <= tree.size(); ++id) {
    if (tree.node(id).leaf()) continue;
    for (const DirectedEdge& e : tree.node(id).edges) {
      const Vec2& a = domain.point(e.first);
      const Vec2& b = domain.point(e.second);
      stack.assign(tree.node(id).children.begin(), tree.node(id).children.end());
      while (!stack.empty()) {
        PartitionNode& d = tree.node(stack.back());
        stack.pop_back();
        const auto [t0, t1] = clip(a, b, d.box);
        if (!(t0 <= t1)) continue;
        d.obstacles.push_back(e);
        if (!d.leaf()) stack.insert(stack.end(), d.children.begin(), d.children.end());
      }
    }
  }
}

// A leaf that nothing passes through lies wholly inside or outside the region. Its seed goes at
// the centre of its wall, which must have room for it.
void seedEmptyLeaves(PartitionTree& tree, const Domain& domain, const DomainTopology& topology,
                     const SizeField& size) {
  for (PartitionNode& n : tree.nodes) {
    if (!n.leaf() || !n.walled || !n.edges.empty() || !n.obstacles.empty() ||
        !n.freeVertices.empty() || n.wall.empty())
      continue;
    const Vec2 centre = n.wall.center();
    const Vec2 half = 0.5 * n.wall.size();
    n.seeded =
        std::min(half.x(), half.y()) > size.size(centre) && insideRegion(domain, topology, centre);
  }
}

}  // namespace

PartitionTree buildPartitionTree(const Domain& domain, const DomainTopology& topology,
                                 const SizeField& size, const PartitionOptions& options) {
  PartitionTree tree;
  BBox bounds = domain.bounds();
  if (bounds.empty()) bounds = BBox{Vec2(0, 0), Vec2(1, 1)};
  PartitionNode root;
  root.id = 1;
  root.box = bounds.inflated(0.01 * std::max(bounds.diagonal(), 1e-300));
  root.wall = root.box;
  root.walled = false;
  tree.nodes.push_back(root);
  const int firstAxis = root.box.size().x() >= root.box.size().y() ? 0 : 1;
  const DensityMap densities(root.box, size, domain, topology);

  std::deque<PendingNode> queue;
  queue.push_back({1, frontNodes(domain, topology)});
  while (!queue.empty()) {
    PendingNode pending = std::move(queue.front());
    queue.pop_front();
    const int id = pending.id;
    const BBox box = tree.node(id).box;
    const int depth = tree.node(id).depth;
    const double density = densities.mean(box);
    const double expected =
        regionAreaInBox(domain, topology, box) * density / kEquilateralAreaFactor;
    tree.node(id).expectedTriangles = expected;
    const int axis = (firstAxis + depth) % 2;
    const double extent = box.max[axis] - box.min[axis];
    const double h = 1.0 / std::sqrt(std::max(density, 1e-300));
    // Each child must keep room for its empty zone and a layer of triangles.
    if (!(expected > options.leafTriangles) || depth >= kMaxDepth ||
        !(extent >= 4.0 * (options.emptyZone + 1.0) * h))
      continue;
    splitNode(tree, id, axis, pending.frontNodes, size, options, queue);
  }
  tree.expectedTriangles = tree.root().expectedTriangles;
  placeWalls(tree, size);
  computeHeights(tree);
  assignEdges(tree, domain, topology);
  seedEmptyLeaves(tree, domain, topology, size);
  return tree;
}

}  // namespace fm
