#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "ui/view/poly_actor.h"
#include "ui/view/view_layer.h"

namespace fm::ui {

// What the current tool shows while it works: the chain being drawn with its rubber band to the
// cursor, the item under the cursor, the snapped position, the selection rectangle.
class ToolOverlayLayer : public ViewLayer {
  Q_OBJECT

 public:
  explicit ToolOverlayLayer(QObject* parent = nullptr);

  // The points placed so far and where the next one would go; `closing` when the next click
  // closes the loop (the rubber band then returns to the first point).
  void setChain(const std::vector<Vec2>& points, const std::optional<Vec2>& next, bool closed,
                bool closing);
  void setHover(const std::optional<Vec2>& vertex,
                const std::optional<std::pair<Vec2, Vec2>>& segment);
  void setSnap(const std::optional<Vec2>& point);
  void setRubberBand(const std::optional<BBox>& box);
  void clearAll();

  void attach(VtkView& view) override;
  void detach(VtkView& view) override;
  void viewChanged(const VtkView& view) override;

 protected:
  void applyVisibility() override;

 private:
  std::vector<PolyActor*> actors();

  PolyActor chainLines_;
  PolyActor chainPoints_;
  PolyActor rubberBand_;
  PolyActor hoverPoint_;
  PolyActor hoverSegment_;
  PolyActor snapPoint_;
  PolyActor selectionBox_;
};

}  // namespace fm::ui
