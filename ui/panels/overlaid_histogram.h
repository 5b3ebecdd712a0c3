#pragma once

#include <QColor>
#include <QString>
#include <QWidget>
#include <vector>

#include "core/quality/quality_stats.h"

namespace fm::ui {

// Histograms of the same bins drawn over each other, in the order given (the later ones
// translucent over the earlier), each with its colours and its name in a legend at the top left.
// A dashed line marks the poor-quality threshold. Bar heights are proportional to the square root
// of the counts, so a few poor triangles still show beside thousands of good ones.
class OverlaidHistogram : public QWidget {
  Q_OBJECT

 public:
  struct Series {
    QualityHistogram histogram;
    QColor fill;
    QColor edge;
    QString label;
  };

  explicit OverlaidHistogram(QWidget* parent = nullptr);

  // The first series' bins frame the chart; the others should have the same range.
  void setSeries(std::vector<Series> series);
  const std::vector<Series>& series() const { return series_; }
  void setThreshold(double threshold);
  double threshold() const { return threshold_; }
  // A caption under the value axis ("radius ratio ρ"); none by default.
  void setAxisTitle(const QString& title);

  QSize sizeHint() const override { return {280, 170}; }
  QSize minimumSizeHint() const override { return {160, 90}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<Series> series_;
  double threshold_ = 0.5;
  QString axisTitle_;
};

}  // namespace fm::ui
