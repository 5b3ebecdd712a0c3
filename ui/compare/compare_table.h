#pragma once

#include <QColor>
#include <QTableWidget>
#include <optional>

#include "ui/compare/compare_stats.h"

namespace fm::ui {

// The compare view's figures: one row per measure, one column per side, the better value of the
// quality rows in bold. A side without a mesh shows a dash in every row.
class CompareTable : public QTableWidget {
  Q_OBJECT

 public:
  enum Row {
    Triangles,
    Points,
    Milliseconds,
    MinRho,
    MeanRho,
    MinAngle,
    MaxAngle,
    PoorRho,
    SmallAngle,
    RowCount
  };

  explicit CompareTable(QWidget* parent = nullptr);

  // Column `side` (0 or 1): its header and its figures.
  void setSide(int side, const QString& label, const QColor& colour,
               const std::optional<CompareStats>& stats);

  // The value a row shows, as the table writes it.
  static QString cellText(Row row, const CompareStats& stats);

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 private:
  void markBetter();

  std::optional<CompareStats> stats_[2];
};

}  // namespace fm::ui
