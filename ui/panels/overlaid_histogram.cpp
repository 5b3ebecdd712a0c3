#include "ui/panels/overlaid_histogram.h"

#include <QFontMetrics>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>

#include "ui/panels/count_scale.h"
#include "ui/style/colours.h"

namespace fm::ui {

namespace {

int largestCount(const QualityHistogram& h) {
  return h.counts.empty() ? 0 : *std::max_element(h.counts.begin(), h.counts.end());
}

}  // namespace

OverlaidHistogram::OverlaidHistogram(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void OverlaidHistogram::setSeries(std::vector<Series> series) {
  series_ = std::move(series);
  update();
}

void OverlaidHistogram::setThreshold(double threshold) {
  threshold_ = threshold;
  update();
}

void OverlaidHistogram::setAxisTitle(const QString& title) {
  axisTitle_ = title;
  update();
}

void OverlaidHistogram::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QFontMetrics fm(font());
  const int textHeight = fm.height();
  const double below = textHeight + 6.0 + (axisTitle_.isEmpty() ? 0.0 : textHeight);
  const QRectF plot(QPointF(fm.horizontalAdvance("0000") + 6.0, textHeight + 8.0),
                    QPointF(width() - 8.0, height() - below));
  if (plot.width() < 20 || plot.height() < 20) return;

  static const QualityHistogram kEmpty;
  const QualityHistogram& frame = series_.empty() ? kEmpty : series_.front().histogram;
  const int bins = frame.bins();
  int top = 1;
  for (const Series& s : series_) top = std::max(top, largestCount(s.histogram));
  const double span = frame.hi - frame.lo;
  auto xOf = [&](double value) {
    return plot.left() + (span > 0 ? (value - frame.lo) / span : 0.0) * plot.width();
  };
  auto yOf = [&](int count) {
    return plot.bottom() - plot.height() * countShare(count, top, CountScale::SquareRoot);
  };
  auto barsOf = [&](const QualityHistogram& h) {
    QPainterPath path;
    for (int b = 0; b < h.bins(); ++b)
      if (h.counts[static_cast<size_t>(b)] > 0)
        path.addRect(QRectF(QPointF(xOf(h.binStart(b)), yOf(h.counts[static_cast<size_t>(b)])),
                            QPointF(xOf(h.binStart(b) + h.binWidth()), plot.bottom())));
    return path;
  };

  // Axes, with the value range below and the tallest bar's count on the left.
  p.setPen(QPen(colours::kGridAxis, 1));
  p.drawLine(plot.bottomLeft(), plot.bottomRight());
  p.drawLine(plot.bottomLeft(), plot.topLeft());
  p.setPen(colours::kText);
  p.drawText(QRectF(0, plot.top() - textHeight / 2.0, plot.left() - 4, textHeight),
             Qt::AlignRight | Qt::AlignVCenter, QString::number(top));
  p.drawText(QRectF(0, plot.bottom() - textHeight / 2.0, plot.left() - 4, textHeight),
             Qt::AlignRight | Qt::AlignVCenter, "0");
  for (double value : {frame.lo, 0.5 * (frame.lo + frame.hi), frame.hi})
    p.drawText(QRectF(xOf(value) - 30, plot.bottom() + 2, 60, textHeight), Qt::AlignCenter,
               QString::number(value, 'g', 3));
  if (!axisTitle_.isEmpty())
    p.drawText(QRectF(plot.left(), plot.bottom() + 2 + textHeight, plot.width(), textHeight),
               Qt::AlignCenter, axisTitle_);
  if (bins == 0) return;

  for (const Series& s : series_) {
    p.setPen(QPen(s.edge, 1));
    p.setBrush(s.fill);
    p.drawPath(barsOf(s.histogram));
  }

  if (threshold_ > frame.lo && threshold_ < frame.hi) {
    p.setPen(QPen(colours::kInvalid, 1, Qt::DashLine));
    p.drawLine(QPointF(xOf(threshold_), plot.top()), QPointF(xOf(threshold_), plot.bottom()));
  }

  // The legend, top left.
  double x = plot.left() + 6;
  const double y = 3;
  for (const Series& s : series_) {
    if (s.label.isEmpty()) continue;
    p.setPen(QPen(s.edge, 1));
    p.setBrush(s.fill);
    p.drawRect(QRectF(x, y + 2, textHeight - 4, textHeight - 4));
    x += textHeight;
    p.setPen(colours::kText);
    p.drawText(QPointF(x, y + fm.ascent()), s.label);
    x += fm.horizontalAdvance(s.label) + 12;
  }
}

}  // namespace fm::ui
