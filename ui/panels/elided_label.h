#pragma once

#include <QLabel>
#include <QPainter>

namespace fm::ui {

// A one-line label that shortens its text with "…" instead of pushing its neighbours away (a
// message of several lines is shown on one); the whole text stays in the tooltip.
class ElidedLabel : public QLabel {
 public:
  using QLabel::QLabel;

  void setFullText(const QString& text) {
    setText(text.simplified());
    setToolTip(text);
    update();
  }
  QSize minimumSizeHint() const override { return {40, QLabel::minimumSizeHint().height()}; }
  QSize sizeHint() const override {
    return {std::min(QLabel::sizeHint().width(), maximumWidth()), QLabel::sizeHint().height()};
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter painter(this);
    const QRect r = contentsRect().adjusted(margin() + 6, 0, -margin() - 6, 0);
    painter.setPen(palette().color(foregroundRole()));
    painter.drawText(r, Qt::AlignLeft | Qt::AlignVCenter,
                     fontMetrics().elidedText(text(), Qt::ElideRight, r.width()));
  }
};

}  // namespace fm::ui
