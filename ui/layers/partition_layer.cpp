#include "ui/layers/partition_layer.h"

#include <vector>

#include "ui/view/vtk_view.h"

namespace fm::ui {

namespace {
// Blue, apart from the near-black boundary they cross and darker than the pastel leaves.
const QColor kCut{0x25, 0x5f, 0xa0};
// The animation's marks: the newest cut and the node at work in one warm colour, apart from the
// pastel leaves and the grey merges; its front in a deep magenta, over the boundary it may be.
const QColor kCurrent{0xe6, 0x55, 0x0d};
const QColor kFront{0xb3, 0x00, 0x5a};
}  // namespace

PartitionLayer::PartitionLayer(QObject* parent)
    : ViewLayer(parent),
      major_(PolyActor::Kind::Lines, kCut, layer_depth::kPartition),
      minor_(PolyActor::Kind::Lines, kCut, layer_depth::kPartition),
      current_(PolyActor::Kind::Lines, kCurrent, layer_depth::kPartition + 0.01),
      focus_(PolyActor::Kind::Lines, kCurrent, layer_depth::kPartition + 0.02),
      front_(PolyActor::Kind::Lines, kFront, layer_depth::kBoundary + 0.01) {
  major_.setSize(2.0);
  minor_.setSize(1.5);
  minor_.setOpacity(0.8);
  current_.setSize(3.5);
  focus_.setSize(2.5);
  front_.setSize(2.0);
}

void PartitionLayer::setTree(std::shared_ptr<const PartitionTree> tree, const BBox& clip) {
  tree_ = std::move(tree);
  clip_ = clip;
  progress_ = {};
  rebuild();
}

void PartitionLayer::setProgress(Progress progress) {
  progress_ = std::move(progress);
  rebuild();
}

void PartitionLayer::rebuild() {
  std::vector<Vec2> majorPoints, minorPoints, currentPoints;
  std::vector<int> majorIds, minorIds, currentIds;
  cuts_ = 0;
  highlighted_ = -1;
  auto addSegment = [](std::vector<Vec2>& points, std::vector<int>& ids, const Vec2& a,
                       const Vec2& b) {
    ids.push_back(static_cast<int>(points.size()));
    points.push_back(a);
    ids.push_back(static_cast<int>(points.size()));
    points.push_back(b);
  };
  auto clipped = [this](BBox b) {
    if (!clip_.empty()) {
      b.min = b.min.cwiseMax(clip_.min);
      b.max = b.max.cwiseMin(clip_.max);
    }
    return b;
  };
  if (tree_)
    for (const PartitionNode& node : tree_->nodes) {
      if (node.leaf() || node.axis < 0) continue;
      // Cuts are made breadth first, which is the order of the node ids.
      if (progress_.cuts >= 0 && cuts_ >= progress_.cuts) break;
      const BBox b = clipped(node.box);
      const Vec2 from = node.axis == 0 ? Vec2(node.cut, b.min.y()) : Vec2(b.min.x(), node.cut);
      const Vec2 to = node.axis == 0 ? Vec2(node.cut, b.max.y()) : Vec2(b.max.x(), node.cut);
      if (node.id == progress_.currentCut) {
        addSegment(currentPoints, currentIds, from, to);
        highlighted_ = node.id;
      } else if (node.depth <= 1) {
        addSegment(majorPoints, majorIds, from, to);
      } else {
        addSegment(minorPoints, minorIds, from, to);
      }
      ++cuts_;
    }
  major_.setGeometry(majorPoints, majorIds);
  minor_.setGeometry(minorPoints, minorIds);
  current_.setGeometry(currentPoints, currentIds);

  std::vector<Vec2> focusPoints;
  std::vector<int> focusIds;
  if (!progress_.focus.empty()) {
    const BBox b = clipped(progress_.focus);
    const Vec2 corners[4] = {b.min, Vec2(b.max.x(), b.min.y()), b.max, Vec2(b.min.x(), b.max.y())};
    for (int i = 0; i < 4; ++i) addSegment(focusPoints, focusIds, corners[i], corners[(i + 1) % 4]);
  }
  focus_.setGeometry(focusPoints, focusIds);
  std::vector<int> frontIds(progress_.front.size() / 2 * 2);
  for (size_t i = 0; i < frontIds.size(); ++i) frontIds[i] = static_cast<int>(i);
  front_.setGeometry(progress_.front, frontIds);
  applyVisibility();
  emit changed();
}

void PartitionLayer::attach(VtkView& view) {
  for (PolyActor* a : {&major_, &minor_, &current_, &focus_, &front_}) a->addTo(view.renderer());
  applyVisibility();
}

void PartitionLayer::detach(VtkView& view) {
  for (PolyActor* a : {&major_, &minor_, &current_, &focus_, &front_})
    a->removeFrom(view.renderer());
}

void PartitionLayer::viewChanged(const VtkView& view) {
  for (PolyActor* a : {&major_, &minor_, &current_, &focus_, &front_})
    a->setDevicePixelRatio(view.devicePixelRatioF());
}

void PartitionLayer::applyVisibility() {
  for (PolyActor* a : {&major_, &minor_, &current_, &focus_, &front_})
    a->setVisible(isVisible() && !a->empty());
}

}  // namespace fm::ui
