#include "ui/compare/compare_table.h"

#include <QHeaderView>
#include <QLocale>
#include <QPainter>
#include <QPixmap>
#include <algorithm>

namespace fm::ui {

namespace {

QString rowTitle(CompareTable::Row row) {
  switch (row) {
    case CompareTable::Triangles:
      return CompareTable::tr("Triangles");
    case CompareTable::Points:
      return CompareTable::tr("Points");
    case CompareTable::Milliseconds:
      return CompareTable::tr("Time (ms)");
    case CompareTable::MinRho:
      return CompareTable::tr("Min \u03c1");
    case CompareTable::MeanRho:
      return CompareTable::tr("Mean \u03c1");
    case CompareTable::MinAngle:
      return CompareTable::tr("Min angle");
    case CompareTable::MaxAngle:
      return CompareTable::tr("Max angle");
    case CompareTable::PoorRho:
      return CompareTable::tr("\u03c1 < %1").arg(kComparePoorRho);
    case CompareTable::SmallAngle:
      return CompareTable::tr("Angle < %1\u00b0").arg(kCompareSmallAngle);
    case CompareTable::RowCount:
      break;
  }
  return {};
}

// The value compared to pick the better side; nothing for the rows where neither is better.
std::optional<double> merit(CompareTable::Row row, const CompareStats& s) {
  switch (row) {
    case CompareTable::Milliseconds:
      return -s.milliseconds;
    case CompareTable::MinRho:
      return s.minRho;
    case CompareTable::MeanRho:
      return s.meanRho;
    case CompareTable::MinAngle:
      return s.minAngle;
    case CompareTable::MaxAngle:
      return -s.maxAngle;
    case CompareTable::PoorRho:
      return -s.poorRho;
    case CompareTable::SmallAngle:
      return -s.smallAngle;
    default:
      return std::nullopt;
  }
}

QIcon swatch(const QColor& colour) {
  QPixmap pixmap(12, 12);
  pixmap.fill(colour);
  QPainter p(&pixmap);
  p.setPen(colour.darker(150));
  p.drawRect(0, 0, 11, 11);
  return QIcon(pixmap);
}

}  // namespace

CompareTable::CompareTable(QWidget* parent) : QTableWidget(RowCount, 2, parent) {
  setObjectName("compareTable");
  QStringList rows;
  for (int r = 0; r < RowCount; ++r) rows << rowTitle(static_cast<Row>(r));
  setVerticalHeaderLabels(rows);
  setHorizontalHeaderLabels({QString(), QString()});
  horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionMode(QAbstractItemView::NoSelection);
  setFocusPolicy(Qt::NoFocus);
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  for (int r = 0; r < RowCount; ++r)
    for (int c = 0; c < 2; ++c) {
      auto* item = new QTableWidgetItem(QStringLiteral("\u2014"));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      setItem(r, c, item);
    }
}

QSize CompareTable::sizeHint() const {
  // Every row in sight, whatever the header's icons make its height.
  const int rowsHeight = verticalHeader()->defaultSectionSize() * RowCount;
  const int headerHeight =
      std::max(horizontalHeader()->sizeHint().height(), fontMetrics().height() + 10);
  return {360, rowsHeight + headerHeight + 2 * frameWidth() + 2};
}

QSize CompareTable::minimumSizeHint() const {
  return {240, sizeHint().height()};
}

QString CompareTable::cellText(Row row, const CompareStats& s) {
  const QLocale locale;
  switch (row) {
    case Triangles:
      return locale.toString(s.triangles);
    case Points:
      return locale.toString(s.points);
    case Milliseconds:
      return QString::number(s.milliseconds, 'f', s.milliseconds < 10 ? 1 : 0);
    case MinRho:
      return QString::number(s.minRho, 'f', 3);
    case MeanRho:
      return QString::number(s.meanRho, 'f', 3);
    case MinAngle:
      return QString::number(s.minAngle, 'f', 1) + QStringLiteral("\u00b0");
    case MaxAngle:
      return QString::number(s.maxAngle, 'f', 1) + QStringLiteral("\u00b0");
    case PoorRho:
      return locale.toString(s.poorRho);
    case SmallAngle:
      return locale.toString(s.smallAngle);
    case RowCount:
      break;
  }
  return {};
}

void CompareTable::setSide(int side, const QString& label, const QColor& colour,
                           const std::optional<CompareStats>& stats) {
  if (side < 0 || side > 1) return;
  auto* header = new QTableWidgetItem(swatch(colour), label);
  setHorizontalHeaderItem(side, header);
  updateGeometry();
  stats_[side] = stats;
  for (int r = 0; r < RowCount; ++r)
    item(r, side)->setText(stats ? cellText(static_cast<Row>(r), *stats)
                                 : QStringLiteral("\u2014"));
  markBetter();
}

void CompareTable::markBetter() {
  for (int r = 0; r < RowCount; ++r) {
    int better = -1;
    if (stats_[0] && stats_[1]) {
      const auto a = merit(static_cast<Row>(r), *stats_[0]);
      const auto b = merit(static_cast<Row>(r), *stats_[1]);
      // Equal as shown is not better.
      if (a && b &&
          cellText(static_cast<Row>(r), *stats_[0]) != cellText(static_cast<Row>(r), *stats_[1]))
        better = *a > *b ? 0 : 1;
    }
    for (int c = 0; c < 2; ++c) {
      QFont font = item(r, c)->font();
      font.setBold(c == better);
      item(r, c)->setFont(font);
    }
  }
}

}  // namespace fm::ui
