#pragma once

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <QColor>
#include <QRectF>
#include <QString>
#include <vector>

#include "ui/view/screen_rectangles.h"

class vtkRenderer;
class vtkTextActor;

namespace fm::ui {

// A small screen-fixed legend of colour swatches and labels (the partition colouring's, in place
// of the colour bar) in the view's top right corner: a title, then one row per entry, on a light
// backing as wide as its longest text needs.
class ColourLegend {
 public:
  struct Row {
    std::vector<QColor> swatch;  // drawn side by side in one swatch
    QString text;
  };

  ColourLegend();
  ~ColourLegend();
  ColourLegend(const ColourLegend&) = delete;
  ColourLegend& operator=(const ColourLegend&) = delete;

  void addTo(vtkRenderer* renderer);
  void removeFrom(vtkRenderer* renderer);
  void setContent(const QString& title, std::vector<Row> rows);
  const std::vector<Row>& rows() const { return rows_; }
  // Lays the legend out for a view of this size (logical pixels).
  void layOut(double viewWidth, double viewHeight, double devicePixelRatio);
  void setVisible(bool visible);
  bool isVisible() const { return visible_; }
  // The backing, in widget coordinates (logical pixels, origin top left).
  QRectF box() const { return box_; }
  // The gap between the backing and the view's edges, logical pixels.
  static constexpr double kMargin = 8.0;

 private:
  void rebuild();

  QString title_;
  std::vector<Row> rows_;
  ScreenRectangles rectangles_;                       // the backing and the swatches
  std::vector<vtkSmartPointer<vtkTextActor>> texts_;  // the title, then one per row
  vtkRenderer* renderer_ = nullptr;
  double viewWidth_ = 0.0;
  double viewHeight_ = 0.0;
  double dpr_ = 1.0;
  QRectF box_;
  bool visible_ = true;
};

}  // namespace fm::ui
