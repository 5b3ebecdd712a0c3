#include "ui/layers/tool_overlay_layer.h"

#include "ui/style/colours.h"
#include "ui/view/vtk_view.h"

namespace fm::ui {

namespace {

void addLine(std::vector<Vec2>& pts, std::vector<int>& ids, const Vec2& a, const Vec2& b) {
  ids.push_back(static_cast<int>(pts.size()));
  pts.push_back(a);
  ids.push_back(static_cast<int>(pts.size()));
  pts.push_back(b);
}

}  // namespace

ToolOverlayLayer::ToolOverlayLayer(QObject* parent)
    : ViewLayer(parent),
      chainLines_(PolyActor::Kind::Lines, colours::kDrawing, layer_depth::kTool),
      chainPoints_(PolyActor::Kind::Points, colours::kDrawing, layer_depth::kTool + 0.1),
      rubberBand_(PolyActor::Kind::Lines, colours::kDrawing.lighter(150), layer_depth::kTool),
      hoverPoint_(PolyActor::Kind::Points, colours::kHover, layer_depth::kTool + 0.2),
      hoverSegment_(PolyActor::Kind::Lines, colours::kHover, layer_depth::kTool - 0.1),
      snapPoint_(PolyActor::Kind::Points, colours::kDrawing.darker(130), layer_depth::kTool + 0.3),
      selectionBox_(PolyActor::Kind::Lines, colours::kSelection, layer_depth::kTool) {
  chainLines_.setSize(2.5);
  chainPoints_.setSize(8.0);
  rubberBand_.setSize(1.5);
  hoverPoint_.setSize(12.0);
  hoverSegment_.setSize(5.0);
  snapPoint_.setSize(5.0);
  selectionBox_.setSize(1.5);
}

std::vector<PolyActor*> ToolOverlayLayer::actors() {
  return {&chainLines_,   &chainPoints_, &rubberBand_,  &hoverPoint_,
          &hoverSegment_, &snapPoint_,   &selectionBox_};
}

void ToolOverlayLayer::attach(VtkView& view) {
  for (PolyActor* a : actors()) a->addTo(view.renderer());
  applyVisibility();
}

void ToolOverlayLayer::detach(VtkView& view) {
  for (PolyActor* a : actors()) a->removeFrom(view.renderer());
}

void ToolOverlayLayer::viewChanged(const VtkView& view) {
  for (PolyActor* a : actors()) a->setDevicePixelRatio(view.devicePixelRatioF());
}

void ToolOverlayLayer::setChain(const std::vector<Vec2>& points, const std::optional<Vec2>& next,
                                bool closed, bool closing) {
  std::vector<Vec2> pts, bandPts;
  std::vector<int> ids, bandIds;
  for (size_t i = 0; i + 1 < points.size(); ++i) addLine(pts, ids, points[i], points[i + 1]);
  if (closed && points.size() > 2) addLine(pts, ids, points.back(), points.front());
  if (!points.empty() && next) {
    addLine(bandPts, bandIds, points.back(), closing ? points.front() : *next);
    if (closed && !closing && points.size() > 1) addLine(bandPts, bandIds, *next, points.front());
  }
  chainLines_.setGeometry(pts, ids);
  rubberBand_.setGeometry(bandPts, bandIds);
  std::vector<int> pointIds(points.size());
  for (size_t i = 0; i < points.size(); ++i) pointIds[i] = static_cast<int>(i);
  chainPoints_.setGeometry(points, pointIds);
  emit changed();
}

void ToolOverlayLayer::setHover(const std::optional<Vec2>& vertex,
                                const std::optional<std::pair<Vec2, Vec2>>& segment) {
  if (vertex)
    hoverPoint_.setGeometry({*vertex}, {0});
  else
    hoverPoint_.clear();
  if (segment)
    hoverSegment_.setGeometry({segment->first, segment->second}, {0, 1});
  else
    hoverSegment_.clear();
  emit changed();
}

void ToolOverlayLayer::setSnap(const std::optional<Vec2>& point) {
  if (point)
    snapPoint_.setGeometry({*point}, {0});
  else
    snapPoint_.clear();
  emit changed();
}

void ToolOverlayLayer::setRubberBand(const std::optional<BBox>& box) {
  if (box && !box->empty()) {
    std::vector<Vec2> pts;
    std::vector<int> ids;
    const Vec2 a = box->min, c = box->max, b(c.x(), a.y()), d(a.x(), c.y());
    addLine(pts, ids, a, b);
    addLine(pts, ids, b, c);
    addLine(pts, ids, c, d);
    addLine(pts, ids, d, a);
    selectionBox_.setGeometry(pts, ids);
  } else {
    selectionBox_.clear();
  }
  emit changed();
}

void ToolOverlayLayer::clearAll() {
  for (PolyActor* a : actors()) a->clear();
  emit changed();
}

void ToolOverlayLayer::applyVisibility() {
  for (PolyActor* a : actors()) a->setVisible(isVisible());
}

}  // namespace fm::ui
