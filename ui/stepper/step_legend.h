#pragma once

#include <QSize>
#include <QStringList>
#include <QWidget>
#include <array>

#include "ui/stepper/front_step_phase.h"

class QPainter;

namespace fm::ui {

// What the step overlay draws beyond its fixed parts (the front and queue head, the base edge,
// Opt, the ball, the new triangle and the front edges removed and added), so that the legend
// lists only the entries of the step shown.
struct StepLegendContent {
  std::array<bool, kVerdictCount> verdicts{};  // candidates drawn with this verdict's colour
  bool crossing = false;                       // a rejected side crosses the front
  bool problem = false;
  bool picked = false;  // a candidate ringed
  // Every entry: the room the view keeps for the legend, whatever the step.
  static StepLegendContent full();
  bool operator==(const StepLegendContent&) const = default;
};

// The legend of the step overlay's colours, painted the same way in the view (a small widget
// over its top-left corner) and on exported step images.
QFont stepLegendFont(const QFont& base);  // a little smaller than the base
QSize stepLegendSize(const QFont& font, const StepLegendContent& content);
void paintStepLegend(QPainter& painter, const QPoint& topLeft, const QFont& font,
                     const StepLegendContent& content);
// The entries' texts, top to bottom.
QStringList stepLegendTexts(const StepLegendContent& content);

class StepLegendWidget : public QWidget {
  Q_OBJECT

 public:
  explicit StepLegendWidget(QWidget* parent = nullptr);
  QSize sizeHint() const override;
  void setContent(const StepLegendContent& content);
  const StepLegendContent& content() const { return content_; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  StepLegendContent content_;
};

}  // namespace fm::ui
