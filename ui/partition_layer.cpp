#include "ui/partition_layer.h"

#include <vector>

#include "ui/vtk_view.h"

namespace fm::ui {

namespace {
const QColor kCut{0x26, 0x32, 0x3f};
}  // namespace

PartitionLayer::PartitionLayer(QObject* parent)
    : ViewLayer(parent),
      major_(PolyActor::Kind::Lines, kCut, layer_depth::kPartition),
      minor_(PolyActor::Kind::Lines, kCut, layer_depth::kPartition) {
  major_.setSize(2.5);
  minor_.setSize(1.5);
  minor_.setOpacity(0.75);
}

void PartitionLayer::setTree(std::shared_ptr<const PartitionTree> tree, const BBox& clip) {
  tree_ = std::move(tree);
  std::vector<Vec2> majorPoints, minorPoints;
  std::vector<int> majorIds, minorIds;
  cuts_ = 0;
  if (tree_)
    for (const PartitionNode& node : tree_->nodes) {
      if (node.leaf() || node.axis < 0) continue;
      BBox b = node.box;
      if (!clip.empty()) {
        b.min = b.min.cwiseMax(clip.min);
        b.max = b.max.cwiseMin(clip.max);
      }
      const Vec2 from = node.axis == 0 ? Vec2(node.cut, b.min.y()) : Vec2(b.min.x(), node.cut);
      const Vec2 to = node.axis == 0 ? Vec2(node.cut, b.max.y()) : Vec2(b.max.x(), node.cut);
      auto& points = node.depth <= 1 ? majorPoints : minorPoints;
      auto& ids = node.depth <= 1 ? majorIds : minorIds;
      ids.push_back(static_cast<int>(points.size()));
      points.push_back(from);
      ids.push_back(static_cast<int>(points.size()));
      points.push_back(to);
      ++cuts_;
    }
  major_.setGeometry(majorPoints, majorIds);
  minor_.setGeometry(minorPoints, minorIds);
  applyVisibility();
  emit changed();
}

void PartitionLayer::attach(VtkView& view) {
  major_.addTo(view.renderer());
  minor_.addTo(view.renderer());
  applyVisibility();
}

void PartitionLayer::detach(VtkView& view) {
  major_.removeFrom(view.renderer());
  minor_.removeFrom(view.renderer());
}

void PartitionLayer::viewChanged(const VtkView& view) {
  major_.setDevicePixelRatio(view.devicePixelRatioF());
  minor_.setDevicePixelRatio(view.devicePixelRatioF());
}

void PartitionLayer::applyVisibility() {
  major_.setVisible(isVisible() && !major_.empty());
  minor_.setVisible(isVisible() && !minor_.empty());
}

}  // namespace fm::ui
