#include "ui/panels/before_after_histogram.h"

#include <QFontMetrics>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "ui/panels/count_scale.h"
#include "ui/style/colours.h"

namespace fm::ui {

namespace {

const QColor kBeforeFill{0xb8, 0xbf, 0xc7};
const QColor kBeforeEdge{0x6b, 0x75, 0x80};
const QColor kAfterFill{0x1f, 0x77, 0xb4, 150};
const QColor kAfterEdge{0x1f, 0x4e, 0x79};

int largestCount(const QualityHistogram& h) {
  return h.counts.empty() ? 0 : *std::max_element(h.counts.begin(), h.counts.end());
}

}  // namespace

BeforeAfterHistogram::BeforeAfterHistogram(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void BeforeAfterHistogram::setBefore(std::optional<QualityHistogram> before) {
  before_ = std::move(before);
  update();
}

void BeforeAfterHistogram::setAfter(QualityHistogram after) {
  after_ = std::move(after);
  update();
}

void BeforeAfterHistogram::setThreshold(double threshold) {
  threshold_ = threshold;
  update();
}

void BeforeAfterHistogram::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QFontMetrics fm(font());
  const int textHeight = fm.height();
  const QRectF plot(QPointF(fm.horizontalAdvance("0000") + 6.0, textHeight + 8.0),
                    QPointF(width() - 8.0, height() - textHeight - 6.0));
  if (plot.width() < 20 || plot.height() < 20) return;

  const QualityHistogram& frame = before_ ? *before_ : after_;
  const int bins = frame.bins();
  const int top = std::max({1, largestCount(after_), before_ ? largestCount(*before_) : 0});
  const double span = frame.hi - frame.lo;
  auto xOf = [&](double value) {
    return plot.left() + (span > 0 ? (value - frame.lo) / span : 0.0) * plot.width();
  };
  // Heights go with the square root of the count, so a few poor triangles still show beside
  // thousands of good ones.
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
  if (bins == 0) return;

  if (before_) {
    p.setPen(QPen(kBeforeEdge, 1));
    p.setBrush(kBeforeFill);
    p.drawPath(barsOf(*before_));
  }
  p.setPen(QPen(kAfterEdge, 1));
  p.setBrush(kAfterFill);
  p.drawPath(barsOf(after_));

  if (threshold_ > frame.lo && threshold_ < frame.hi) {
    p.setPen(QPen(colours::kInvalid, 1, Qt::DashLine));
    p.drawLine(QPointF(xOf(threshold_), plot.top()), QPointF(xOf(threshold_), plot.bottom()));
  }

  // The legend, top left.
  double x = plot.left() + 6;
  const double y = 3;
  auto legend = [&](const QColor& fill, const QColor& edge, const QString& text) {
    p.setPen(QPen(edge, 1));
    p.setBrush(fill);
    p.drawRect(QRectF(x, y + 2, textHeight - 4, textHeight - 4));
    x += textHeight;
    p.setPen(colours::kText);
    p.drawText(QPointF(x, y + fm.ascent()), text);
    x += fm.horizontalAdvance(text) + 12;
  };
  if (before_) {
    legend(kBeforeFill, kBeforeEdge, tr("before"));
    legend(kAfterFill, kAfterEdge, tr("after"));
  } else {
    legend(kAfterFill, kAfterEdge, tr("current mesh"));
  }
}

}  // namespace fm::ui
