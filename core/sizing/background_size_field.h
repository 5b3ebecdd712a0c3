#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/sizing/size_field.h"
#include "core/sizing/size_options.h"

namespace fm {

// A size known at one point: a boundary node (the mean of its edges), a vertex's target size.
struct SizeSample {
  Vec2 position{0, 0};
  double size = 0.0;
};

// A size field on a background quadtree with nodal sizes (seed 002's boundary-derived
// element-size function). The quadtree is refined until each sample's leaf is about as large
// as the sample's size, and 2:1 balanced. The nodal sizes minimise the Dirichlet energy of the
// leaves' node graph with the samples as penalised boundary values, i.e. a discrete Laplace
// equation with the boundary sizes as data, solved once by Eigen's sparse Cholesky. Point
// sources then lower the nodal sizes around them. A lookup is one descent (from a start grid)
// and a bilinear interpolation in the leaf: cheap enough for the mesher's hot loop.
class BackgroundSizeField final : public SizeField {
 public:
  BackgroundSizeField(const BBox& bounds, const std::vector<SizeSample>& samples,
                      const std::vector<PointSource>& sources = {});

  double size(const Vec2& p) const override;
  double minSize(const BBox& box) const override;
  double maxSize() const override { return maxSize_; }

  int leafCount() const { return static_cast<int>(leafValues_.size()); }
  int nodeCount() const { return nodeCount_; }  // background nodes (unknowns of the solve)

 private:
  struct Cell {
    std::int32_t x = 0, y = 0;  // lower-left corner in units of the finest level
    std::int32_t depth = 0;
    std::int32_t child = -1;  // >= 0: first of four children; < 0: leaf number -child - 1
  };
  static constexpr int kMaxDepth = 24;

  int locate(std::int32_t x, std::int32_t y) const;  // the leaf cell containing (x, y)
  void toGrid(const Vec2& p, std::int32_t& x, std::int32_t& y) const;
  int side(int cell) const { return 1 << (kMaxDepth - cells_[static_cast<size_t>(cell)].depth); }
  void split(int cell);
  double cellMin(int cell, const BBox& box) const;

  // The leaves' corner nodes and the graph of the leaf sides between them.
  struct NodeGraph {
    std::vector<Vec2> positions;                // per node
    std::vector<std::array<int, 4>> leafNodes;  // per leaf: corners (x0y0, x1y0, x0y1, x1y1)
    std::vector<std::pair<int, int>> edges;     // (i, j), i < j, sorted
  };
  void refineToSamples(const std::vector<SizeSample>& samples);
  void refineToSources(const std::vector<PointSource>& sources);
  void balance();
  NodeGraph buildNodeGraph();
  Eigen::VectorXd solveSizes(const NodeGraph& graph, const std::vector<SizeSample>& samples,
                             const std::vector<PointSource>& sources) const;
  void storeValues(const NodeGraph& graph, const Eigen::VectorXd& values);
  void buildStartGrid();

  Vec2 origin_{0, 0};
  double width_ = 1.0;  // the root square's side
  double unit_ = 1.0;   // width_ / 2^kMaxDepth
  std::vector<Cell> cells_;
  std::vector<int> start_;  // start grid: the deepest cell at depth <= startDepth_ over each slot
  int startDepth_ = 0;
  std::vector<std::array<double, 4>> leafValues_;  // per leaf: corners (x0y0, x1y0, x0y1, x1y1)
  std::vector<double> cellMin_;                    // per cell: min of its leaves' corners
  double maxSize_ = 0.0;
  int nodeCount_ = 0;
};

}  // namespace fm
