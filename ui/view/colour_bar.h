#pragma once

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <QRectF>
#include <QString>
#include <vector>

#include "ui/view/screen_rectangles.h"

class vtkRenderer;
class vtkScalarsToColors;
class vtkTextActor;

namespace fm::ui {

// A screen-fixed vertical colour scale (the quality colouring's) in the view's top right corner:
// the table's colours from low (bottom) to high, ticks and labels at even steps on its right, a
// title above, on a light backing that just holds them. Its length is a share of the view's
// height within bounds; a view too small to show it beside the data does not show it (fits()).
class ColourBar {
 public:
  // Logical pixels.
  static constexpr double kMinLength = 120.0;
  static constexpr double kMaxLength = 240.0;
  static constexpr double kShareOfHeight = 0.4;
  // Below this length (a very low view) the bar is not shown.
  static constexpr double kLeastLength = 60.0;
  // The gap between the backing and the view's edges.
  static constexpr double kMargin = 8.0;
  // The most of the view's width the bar and its margins may take.
  static constexpr double kMostOfWidth = 0.4;

  ColourBar();
  ~ColourBar();
  ColourBar(const ColourBar&) = delete;
  ColourBar& operator=(const ColourBar&) = delete;

  void addTo(vtkRenderer* renderer);
  void removeFrom(vtkRenderer* renderer);
  // The scale: `table`'s colours over [low, high], labelled with `decimals` decimals. The table
  // is read when the bar is laid out, so call this again after refilling it.
  void setScale(vtkScalarsToColors* table, double low, double high, int decimals,
                const QString& title);
  // Lays the bar out for a view of this size (logical pixels).
  void layOut(double viewWidth, double viewHeight, double devicePixelRatio);
  // Shown when wanted and when it fits.
  void setVisible(bool visible);
  bool isShown() const { return visible_ && fits_; }
  // False when the view is too small to show the bar beside the data.
  bool fits() const { return fits_; }
  // The backing, in widget coordinates (logical pixels, origin top left).
  QRectF box() const { return box_; }
  // The coloured bar itself, in the same coordinates.
  QRectF bar() const { return bar_; }
  const std::vector<QString>& labels() const { return labelTexts_; }

 private:
  void rebuild();

  vtkScalarsToColors* table_ = nullptr;
  double low_ = 0.0;
  double high_ = 1.0;
  int decimals_ = 2;
  QString title_;
  std::vector<QString> labelTexts_;

  ScreenRectangles rectangles_;  // the backing, the scale, its outline and ticks
  vtkNew<vtkTextActor> titleActor_;
  std::vector<vtkSmartPointer<vtkTextActor>> labelActors_;
  vtkRenderer* renderer_ = nullptr;

  double viewWidth_ = 0.0;
  double viewHeight_ = 0.0;
  double dpr_ = 1.0;
  QRectF box_;
  QRectF bar_;
  bool fits_ = false;
  bool visible_ = true;
};

}  // namespace fm::ui
