#include "ui/stepper/step_legend.h"

#include <QCoreApplication>
#include <QPainter>

#include "ui/stepper/front_step_phase.h"

namespace fm::ui {

namespace {

enum class Mark { Line, ThickLine, Ticked, Dot, Ring, Circle, Fill, Cross };

struct Entry {
  Mark mark;
  QColor colour;
  QString text;
};

std::vector<Entry> entries(const StepLegendContent& content) {
  using namespace step_colours;
  const char* context = "StepLegend";
  auto tr = [context](const char* text) { return QCoreApplication::translate(context, text); };
  std::vector<Entry> list{
      {Mark::Ticked, kFront, tr("front (ticks point inside)")},
      {Mark::ThickLine, kQueueHead, tr("next base edge (queue head)")},
      {Mark::ThickLine, kBase, tr("base edge AB")},
      {Mark::Dot, kOpt, tr("Opt")},
      {Mark::Circle, kBall, tr("candidate ball \u03b4")},
      {Mark::Fill, kNewTriangle, tr("new triangle")},
      {Mark::ThickLine, kRemoved, tr("front edge removed")},
      {Mark::ThickLine, kAdded, tr("front edge added")},
  };
  for (Verdict v : {Verdict::Accepted, Verdict::LowerScore, Verdict::CrossesFront,
                    Verdict::Inverted, Verdict::ContainsNode, Verdict::TooCloseToFront,
                    Verdict::TooCloseToNode, Verdict::IsBaseVertex, Verdict::OutsideWall})
    if (content.verdicts[static_cast<size_t>(v)])
      list.push_back({Mark::Dot, verdictColour(v), verdictTitle(v)});
  if (content.crossing)
    list.push_back({Mark::Cross, kCrossing, tr("where a rejected side crosses the front")});
  if (content.problem) list.push_back({Mark::ThickLine, kProblem, tr("front problem")});
  if (content.picked)
    list.push_back({Mark::Ring, kSelected, tr("candidate picked in the Inspector")});
  return list;
}

constexpr int kPadding = 6;
constexpr int kSwatch = 24;

}  // namespace

StepLegendContent StepLegendContent::full() {
  StepLegendContent all;
  all.verdicts.fill(true);
  all.crossing = all.problem = all.picked = true;
  return all;
}

QStringList stepLegendTexts(const StepLegendContent& content) {
  QStringList texts;
  for (const Entry& e : entries(content)) texts.push_back(e.text);
  return texts;
}

QSize stepLegendSize(const QFont& font, const StepLegendContent& content) {
  const QFontMetrics metrics(font);
  int width = 0;
  const auto list = entries(content);
  for (const Entry& e : list) width = std::max(width, metrics.horizontalAdvance(e.text));
  const int row = std::max(metrics.height(), 14);
  return {2 * kPadding + kSwatch + 6 + width, 2 * kPadding + row * static_cast<int>(list.size())};
}

void paintStepLegend(QPainter& painter, const QPoint& topLeft, const QFont& font,
                     const StepLegendContent& content) {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setFont(font);
  const QSize size = stepLegendSize(font, content);
  painter.setPen(QColor(0xc8, 0xd0, 0xd8));
  painter.setBrush(QColor(255, 255, 255, 225));
  painter.drawRoundedRect(QRect(topLeft, size), 5, 5);
  const QFontMetrics metrics(font);
  const int row = std::max(metrics.height(), 14);
  int y = topLeft.y() + kPadding;
  for (const Entry& e : entries(content)) {
    const QPointF centre(topLeft.x() + kPadding + kSwatch / 2.0, y + row / 2.0);
    const QPointF left = centre - QPointF(kSwatch / 2.0 - 2, 0);
    const QPointF right = centre + QPointF(kSwatch / 2.0 - 2, 0);
    QPen pen(e.colour, 2.0);
    painter.setBrush(Qt::NoBrush);
    switch (e.mark) {
      case Mark::Line:
        painter.setPen(pen);
        painter.drawLine(left, right);
        break;
      case Mark::ThickLine:
        pen.setWidthF(4.5);
        painter.setPen(pen);
        painter.drawLine(left, right);
        break;
      case Mark::Ticked:
        painter.setPen(pen);
        painter.drawLine(left + QPointF(0, 3), right + QPointF(0, 3));
        painter.drawLine(centre + QPointF(0, 3), centre + QPointF(0, -4));
        break;
      case Mark::Dot:
        painter.setPen(QPen(e.colour.darker(140), 1.0));
        painter.setBrush(e.colour);
        painter.drawEllipse(centre, 5.0, 5.0);
        break;
      case Mark::Ring:
        painter.setPen(QPen(e.colour, 3.0));
        painter.drawEllipse(centre, 7.0, 7.0);
        break;
      case Mark::Circle:
        painter.setPen(QPen(e.colour, 1.5));
        painter.drawEllipse(centre, 10.0, row / 2.0 - 1);
        break;
      case Mark::Fill:
        painter.setPen(QPen(e.colour.darker(160), 1.5));
        painter.setBrush(e.colour);
        painter.drawPolygon(
            QPolygonF({left + QPointF(0, 5), right + QPointF(0, 5), centre + QPointF(0, -6)}));
        break;
      case Mark::Cross:
        painter.setPen(QPen(e.colour, 2.0));
        painter.drawLine(centre + QPointF(-5, -5), centre + QPointF(5, 5));
        painter.drawLine(centre + QPointF(-5, 5), centre + QPointF(5, -5));
        break;
    }
    painter.setPen(QColor(0x26, 0x32, 0x3f));
    painter.drawText(QRectF(topLeft.x() + kPadding + kSwatch + 6, y, size.width(), row),
                     Qt::AlignLeft | Qt::AlignVCenter, e.text);
    y += row;
  }
  painter.restore();
}

QFont stepLegendFont(const QFont& base) {
  QFont font = base;
  font.setPointSizeF(base.pointSizeF() * 0.85);
  return font;
}

StepLegendWidget::StepLegendWidget(QWidget* parent) : QWidget(parent) {
  setObjectName("stepLegend");
  setFont(stepLegendFont(font()));
  setAttribute(Qt::WA_TransparentForMouseEvents);
  setAttribute(Qt::WA_NoSystemBackground);
  resize(sizeHint());
}

QSize StepLegendWidget::sizeHint() const {
  return stepLegendSize(font(), content_);
}

void StepLegendWidget::setContent(const StepLegendContent& content) {
  if (content == content_) return;
  content_ = content;
  resize(sizeHint());
  update();
}

void StepLegendWidget::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  paintStepLegend(painter, QPoint(0, 0), font(), content_);
}

}  // namespace fm::ui
