#include "core/sizing/background_size_field.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace fm {

namespace {

// A sample's leaf is at most this many sizes wide: the field resolves the boundary's spacing.
constexpr double kLeafPerSize = 2.0;
// Every leaf is at least this deep, so the interior has unknowns of its own.
constexpr int kMinDepth = 3;
// Weight of the samples against the graph's unit edge weights: large, so that the field goes
// through the boundary sizes, finite, so that clustered samples are fitted in least squares.
constexpr double kSampleWeight = 1e3;

std::uint64_t nodeKey(std::int64_t x, std::int64_t y) {
  return (static_cast<std::uint64_t>(x) << 32) | static_cast<std::uint64_t>(y);
}

}  // namespace

BackgroundSizeField::BackgroundSizeField(const BBox& bounds, const std::vector<SizeSample>& samples,
                                         const std::vector<PointSource>& sources) {
  BBox box = bounds;
  for (const SizeSample& s : samples) box.extend(s.position);
  for (const PointSource& s : sources) box.extend(s.position);
  if (box.empty()) box = BBox{Vec2(0, 0), Vec2(1, 1)};
  width_ = std::max(box.size().x(), box.size().y()) * 1.02;
  if (!(width_ > 0)) width_ = 1.0;
  origin_ = box.center() - Vec2(0.5 * width_, 0.5 * width_);
  unit_ = width_ / static_cast<double>(1 << kMaxDepth);
  cells_.push_back({});

  refineToSamples(samples);
  refineToSources(sources);
  balance();
  const NodeGraph graph = buildNodeGraph();
  nodeCount_ = static_cast<int>(graph.positions.size());
  storeValues(graph, solveSizes(graph, samples, sources));
  buildStartGrid();
}

// Refines around each sample until its leaf is about its size.
void BackgroundSizeField::refineToSamples(const std::vector<SizeSample>& samples) {
  for (const SizeSample& s : samples) {
    if (!(s.size > 0)) continue;
    std::int32_t x, y;
    toGrid(s.position, x, y);
    int c = locate(x, y);
    while (side(c) * unit_ > kLeafPerSize * s.size &&
           cells_[static_cast<size_t>(c)].depth < kMaxDepth) {
      split(c);
      c = locate(x, y);
    }
  }
}

// Refines every leaf to the minimum depth and around each source to its blended size.
void BackgroundSizeField::refineToSources(const std::vector<PointSource>& sources) {
  std::vector<int> work;
  for (int c = 0; c < static_cast<int>(cells_.size()); ++c)
    if (cells_[static_cast<size_t>(c)].child < 0) work.push_back(c);
  while (!work.empty()) {
    const int c = work.back();
    work.pop_back();
    const Cell cell = cells_[static_cast<size_t>(c)];
    if (cell.child >= 0 || cell.depth >= kMaxDepth) continue;
    const double s = side(c) * unit_;
    const Vec2 lo = origin_ + Vec2(cell.x, cell.y) * unit_;
    bool refine = cell.depth < kMinDepth;
    for (const PointSource& source : sources) {
      if (!(source.size > 0)) continue;
      const Vec2 nearest = source.position.cwiseMax(lo).cwiseMin(lo + Vec2(s, s));
      const double d = (nearest - source.position).norm();
      if (d <= source.radius && s > kLeafPerSize * (source.size + 0.5 * d)) refine = true;
    }
    if (!refine) continue;
    split(c);
    const int first = cells_[static_cast<size_t>(c)].child;
    for (int k = 0; k < 4; ++k) work.push_back(first + k);
  }
}

// 2:1 balance: no leaf is next to a leaf more than twice its size.
void BackgroundSizeField::balance() {
  std::vector<int> work;
  for (int c = 0; c < static_cast<int>(cells_.size()); ++c)
    if (cells_[static_cast<size_t>(c)].child < 0) work.push_back(c);
  const std::int64_t limit = std::int64_t{1} << kMaxDepth;
  while (!work.empty()) {
    const int c = work.back();
    work.pop_back();
    const Cell cell = cells_[static_cast<size_t>(c)];
    if (cell.child >= 0 || cell.depth < 2) continue;
    const std::int64_t s = side(c), x = cell.x, y = cell.y;
    const std::int64_t probes[4][2] = {
        {x - 1, y + s / 2}, {x + s, y + s / 2}, {x + s / 2, y - 1}, {x + s / 2, y + s}};
    for (const auto& probe : probes) {
      if (probe[0] < 0 || probe[1] < 0 || probe[0] >= limit || probe[1] >= limit) continue;
      const int n =
          locate(static_cast<std::int32_t>(probe[0]), static_cast<std::int32_t>(probe[1]));
      if (cells_[static_cast<size_t>(n)].depth >= cell.depth - 1) continue;
      split(n);
      const int first = cells_[static_cast<size_t>(n)].child;
      for (int k = 0; k < 4; ++k) work.push_back(first + k);
      work.push_back(c);  // the new neighbour may still be too coarse
    }
  }
}

// Leaves, their corner nodes, and the node graph along the leaf sides (hanging midpoints split a
// side in two). Numbers the leaves (cell.child = -leaf - 1).
BackgroundSizeField::NodeGraph BackgroundSizeField::buildNodeGraph() {
  NodeGraph g;
  std::unordered_map<std::uint64_t, int> nodeOf;
  auto node = [&](std::int64_t x, std::int64_t y) {
    auto [it, inserted] = nodeOf.try_emplace(nodeKey(x, y), static_cast<int>(g.positions.size()));
    if (inserted) g.positions.push_back(origin_ + Vec2(double(x), double(y)) * unit_);
    return it->second;
  };
  std::vector<int> leafCell;
  for (int c = 0; c < static_cast<int>(cells_.size()); ++c) {
    Cell& cell = cells_[static_cast<size_t>(c)];
    if (cell.child >= 0) continue;
    const std::int64_t s = side(c);
    cell.child = -static_cast<int>(g.leafNodes.size()) - 1;
    g.leafNodes.push_back({node(cell.x, cell.y), node(cell.x + s, cell.y), node(cell.x, cell.y + s),
                           node(cell.x + s, cell.y + s)});
    leafCell.push_back(c);
  }
  g.edges.reserve(g.leafNodes.size() * 6);
  for (size_t leaf = 0; leaf < g.leafNodes.size(); ++leaf) {
    const Cell& cell = cells_[static_cast<size_t>(leafCell[leaf])];
    const std::int64_t s = side(leafCell[leaf]), x = cell.x, y = cell.y;
    const std::array<int, 4>& n = g.leafNodes[leaf];
    const int sides[4][2] = {{n[0], n[1]}, {n[2], n[3]}, {n[0], n[2]}, {n[1], n[3]}};
    const std::int64_t mids[4][2] = {
        {x + s / 2, y}, {x + s / 2, y + s}, {x, y + s / 2}, {x + s, y + s / 2}};
    for (int k = 0; k < 4; ++k) {
      const int p = sides[k][0], q = sides[k][1];
      const auto mid = s >= 2 ? nodeOf.find(nodeKey(mids[k][0], mids[k][1])) : nodeOf.end();
      if (mid == nodeOf.end()) {
        g.edges.emplace_back(std::min(p, q), std::max(p, q));
      } else {
        g.edges.emplace_back(std::min(p, mid->second), std::max(p, mid->second));
        g.edges.emplace_back(std::min(q, mid->second), std::max(q, mid->second));
      }
    }
  }
  std::sort(g.edges.begin(), g.edges.end());
  g.edges.erase(std::unique(g.edges.begin(), g.edges.end()), g.edges.end());
  return g;
}

// The discrete Laplace problem: min sum_edges (u_i - u_j)^2 + w sum_samples (u(p) - s)^2, then
// the sources lower the nodal sizes around them.
Eigen::VectorXd BackgroundSizeField::solveSizes(const NodeGraph& g,
                                                const std::vector<SizeSample>& samples,
                                                const std::vector<PointSource>& sources) const {
  const auto n = static_cast<Eigen::Index>(g.positions.size());
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(g.edges.size() * 4 + samples.size() * 16);
  for (const auto& [i, j] : g.edges) {
    triplets.emplace_back(i, i, 1.0);
    triplets.emplace_back(j, j, 1.0);
    triplets.emplace_back(i, j, -1.0);
    triplets.emplace_back(j, i, -1.0);
  }
  const size_t laplacian = triplets.size();
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  double lowest = std::numeric_limits<double>::infinity(), highest = 0.0;
  // Per node: the range of the samples in the leaves it is a corner of.
  std::vector<double> nodeLow(static_cast<size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<double> nodeHigh(static_cast<size_t>(n), 0.0);
  for (const SizeSample& s : samples) {
    if (!(s.size > 0)) continue;
    lowest = std::min(lowest, s.size);
    highest = std::max(highest, s.size);
    std::int32_t x, y;
    toGrid(s.position, x, y);
    const int c = locate(x, y);
    const Cell& cell = cells_[static_cast<size_t>(c)];
    const double cs = side(c) * unit_;
    const Vec2 lo = origin_ + Vec2(cell.x, cell.y) * unit_;
    const double u = std::clamp((s.position.x() - lo.x()) / cs, 0.0, 1.0);
    const double v = std::clamp((s.position.y() - lo.y()) / cs, 0.0, 1.0);
    const double w[4] = {(1 - u) * (1 - v), u * (1 - v), (1 - u) * v, u * v};
    const std::array<int, 4>& ids = g.leafNodes[static_cast<size_t>(-cell.child - 1)];
    for (int a = 0; a < 4; ++a) {
      nodeLow[static_cast<size_t>(ids[a])] = std::min(nodeLow[static_cast<size_t>(ids[a])], s.size);
      nodeHigh[static_cast<size_t>(ids[a])] =
          std::max(nodeHigh[static_cast<size_t>(ids[a])], s.size);
      rhs[ids[a]] += kSampleWeight * w[a] * s.size;
      for (int b = 0; b < 4; ++b)
        triplets.emplace_back(ids[a], ids[b], kSampleWeight * w[a] * w[b]);
    }
  }
  Eigen::VectorXd values;
  if (highest > 0) {
    Eigen::SparseMatrix<double> matrix(n, n);
    matrix.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(matrix);
    if (solver.info() == Eigen::Success) values = solver.solve(rhs);
    if (values.size() != n || !values.allFinite()) values = Eigen::VectorXd::Constant(n, lowest);
    // The fit overshoots where one leaf holds samples of very different sizes: a corner goes far
    // outside their range (negative, next to a crossing split 1e4 times finer than its
    // neighbours), and the Laplace equation spreads that over whole regions, which then look as
    // fine as the finest sample. Then solve again with the corners of the samples' leaves held
    // in the range of their samples, and the Laplace equation between them.
    bool overshoot = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      const size_t k = static_cast<size_t>(i);
      overshoot = overshoot || values[i] < nodeLow[k] * (1 - 1e-9) ||
                  (nodeHigh[k] > 0 && values[i] > nodeHigh[k] * (1 + 1e-9));
    }
    if (overshoot) {
      triplets.resize(laplacian);
      Eigen::VectorXd held = Eigen::VectorXd::Zero(n);
      for (Eigen::Index i = 0; i < n; ++i) {
        const size_t k = static_cast<size_t>(i);
        if (!std::isfinite(nodeLow[k])) continue;
        triplets.emplace_back(i, i, kSampleWeight);
        held[i] = kSampleWeight * std::clamp(values[i], nodeLow[k], nodeHigh[k]);
      }
      matrix.setFromTriplets(triplets.begin(), triplets.end());
      solver.compute(matrix);
      if (solver.info() == Eigen::Success) values = solver.solve(held);
      if (values.size() != n || !values.allFinite()) values = Eigen::VectorXd::Constant(n, lowest);
    }
    values = values.cwiseMax(lowest).cwiseMin(highest);  // the maximum principle, against round-off
  } else {
    // No samples: the sources alone set the sizes, over a background of the largest of them.
    double background = 0.0;
    for (const PointSource& s : sources) background = std::max(background, s.size);
    values = Eigen::VectorXd::Constant(n, background > 0 ? background : 1.0);
  }
  for (Eigen::Index i = 0; i < n; ++i)
    for (const PointSource& s : sources) {
      if (!(s.size > 0)) continue;
      const double d = (g.positions[static_cast<size_t>(i)] - s.position).norm();
      const double blended =
          d < s.radius ? s.size + (values[i] - s.size) * d / s.radius : values[i];
      values[i] = std::min(values[i], std::max(blended, s.size));
    }
  return values;
}

// The leaves' corner values and every cell's minimum, for size() and minSize().
void BackgroundSizeField::storeValues(const NodeGraph& g, const Eigen::VectorXd& values) {
  leafValues_.resize(g.leafNodes.size());
  for (size_t leaf = 0; leaf < g.leafNodes.size(); ++leaf)
    for (int k = 0; k < 4; ++k)
      leafValues_[leaf][static_cast<size_t>(k)] = values[g.leafNodes[leaf][static_cast<size_t>(k)]];
  maxSize_ = values.size() > 0 ? values.maxCoeff() : 1.0;
  cellMin_.assign(cells_.size(), std::numeric_limits<double>::infinity());
  for (int c = static_cast<int>(cells_.size()) - 1; c >= 0; --c) {
    const Cell& cell = cells_[static_cast<size_t>(c)];
    double& m = cellMin_[static_cast<size_t>(c)];
    if (cell.child < 0) {
      const auto& corner = leafValues_[static_cast<size_t>(-cell.child - 1)];
      m = std::min({corner[0], corner[1], corner[2], corner[3]});
    } else {
      for (int k = 0; k < 4; ++k) m = std::min(m, cellMin_[static_cast<size_t>(cell.child + k)]);
    }
  }
}

// The start grid skips the first levels of every descent.
void BackgroundSizeField::buildStartGrid() {
  int deepest = 0;
  for (const Cell& cell : cells_) deepest = std::max(deepest, static_cast<int>(cell.depth));
  startDepth_ = std::min(deepest, 7);
  const int slots = 1 << startDepth_;
  start_.resize(static_cast<size_t>(slots) * static_cast<size_t>(slots));
  const int shift = kMaxDepth - startDepth_;
  for (int j = 0; j < slots; ++j)
    for (int i = 0; i < slots; ++i) {
      const std::int32_t x = (i << shift) + (1 << shift) / 2, y = (j << shift) + (1 << shift) / 2;
      int c = 0;
      while (cells_[static_cast<size_t>(c)].child >= 0 &&
             cells_[static_cast<size_t>(c)].depth < startDepth_) {
        const int bit = kMaxDepth - cells_[static_cast<size_t>(c)].depth - 1;
        c = cells_[static_cast<size_t>(c)].child + (((x >> bit) & 1) | (((y >> bit) & 1) << 1));
      }
      start_[static_cast<size_t>(j) * static_cast<size_t>(slots) + static_cast<size_t>(i)] = c;
    }
}

void BackgroundSizeField::toGrid(const Vec2& p, std::int32_t& x, std::int32_t& y) const {
  const double limit = static_cast<double>((1 << kMaxDepth) - 1);
  const double gx = std::clamp((p.x() - origin_.x()) / unit_, 0.0, limit);
  const double gy = std::clamp((p.y() - origin_.y()) / unit_, 0.0, limit);
  x = std::isfinite(gx) ? static_cast<std::int32_t>(gx) : 0;
  y = std::isfinite(gy) ? static_cast<std::int32_t>(gy) : 0;
}

int BackgroundSizeField::locate(std::int32_t x, std::int32_t y) const {
  int c = 0;
  while (cells_[static_cast<size_t>(c)].child >= 0) {
    const int bit = kMaxDepth - cells_[static_cast<size_t>(c)].depth - 1;
    c = cells_[static_cast<size_t>(c)].child + (((x >> bit) & 1) | (((y >> bit) & 1) << 1));
  }
  return c;
}

void BackgroundSizeField::split(int cell) {
  const Cell parent = cells_[static_cast<size_t>(cell)];
  const std::int32_t half = side(cell) / 2;
  const int first = static_cast<int>(cells_.size());
  for (int k = 0; k < 4; ++k)
    cells_.push_back({parent.x + (k & 1) * half, parent.y + (k >> 1) * half, parent.depth + 1, -1});
  cells_[static_cast<size_t>(cell)].child = first;
}

double BackgroundSizeField::size(const Vec2& p) const {
  std::int32_t x, y;
  toGrid(p, x, y);
  const int shift = kMaxDepth - startDepth_;
  int c =
      start_[static_cast<size_t>((y >> shift) << startDepth_) + static_cast<size_t>(x >> shift)];
  while (cells_[static_cast<size_t>(c)].child >= 0) {
    const int bit = kMaxDepth - cells_[static_cast<size_t>(c)].depth - 1;
    c = cells_[static_cast<size_t>(c)].child + (((x >> bit) & 1) | (((y >> bit) & 1) << 1));
  }
  const Cell& cell = cells_[static_cast<size_t>(c)];
  const double s = side(c);
  const double u = std::clamp(((p.x() - origin_.x()) / unit_ - cell.x) / s, 0.0, 1.0);
  const double v = std::clamp(((p.y() - origin_.y()) / unit_ - cell.y) / s, 0.0, 1.0);
  const auto& w = leafValues_[static_cast<size_t>(-cell.child - 1)];
  return (1 - v) * ((1 - u) * w[0] + u * w[1]) + v * ((1 - u) * w[2] + u * w[3]);
}

double BackgroundSizeField::cellMin(int c, const BBox& box) const {
  const Cell& cell = cells_[static_cast<size_t>(c)];
  const double s = side(c) * unit_;
  const Vec2 lo = origin_ + Vec2(cell.x, cell.y) * unit_;
  if (box.min.x() > lo.x() + s || box.max.x() < lo.x() || box.min.y() > lo.y() + s ||
      box.max.y() < lo.y())
    return std::numeric_limits<double>::infinity();
  const bool inside = box.min.x() <= lo.x() && box.max.x() >= lo.x() + s && box.min.y() <= lo.y() &&
                      box.max.y() >= lo.y() + s;
  if (cell.child < 0 || inside) return cellMin_[static_cast<size_t>(c)];
  double m = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) m = std::min(m, cellMin(cell.child + k, box));
  return m;
}

double BackgroundSizeField::minSize(const BBox& box) const {
  // Points outside the root square take the sizes of the nearest leaves.
  const Vec2 lo = origin_, hi = origin_ + Vec2(width_, width_);
  const BBox clamped{box.min.cwiseMax(lo).cwiseMin(hi), box.max.cwiseMax(lo).cwiseMin(hi)};
  const double m = cellMin(0, clamped);
  return std::isfinite(m) ? m : cellMin_[0];
}

}  // namespace fm
