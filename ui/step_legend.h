#pragma once

#include <QSize>
#include <QWidget>

class QPainter;

namespace fm::ui {

// The legend of the step overlay's colours, painted the same way in the view (a small widget
// over its top-left corner) and on exported step images.
QFont stepLegendFont(const QFont& base);  // a little smaller than the base
QSize stepLegendSize(const QFont& font);
void paintStepLegend(QPainter& painter, const QPoint& topLeft, const QFont& font);

class StepLegendWidget : public QWidget {
  Q_OBJECT

 public:
  explicit StepLegendWidget(QWidget* parent = nullptr);
  QSize sizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;
};

}  // namespace fm::ui
