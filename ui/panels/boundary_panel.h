#pragma once

#include <QWidget>

class QAction;
class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace fm::ui {

class BoundaryEditor;
class Document;

// The Boundary dock: what is selected, its target size and marker, resampling of the selected
// loops, and the snapping grid.
class BoundaryPanel : public QWidget {
  Q_OBJECT

 public:
  BoundaryPanel(Document& document, BoundaryEditor& editor, QAction* snapAction,
                QWidget* parent = nullptr);

  void setGridSpacing(double spacing);
  double resampleSpacing() const;
  double cornerAngle() const;

 signals:
  void gridSpacingChanged(double spacing);
  void resampleRequested(double spacing, double cornerAngleDegrees);

 private:
  void updateFromSelection();

  Document& document_;
  BoundaryEditor& editor_;
  QLabel* summary_;
  QDoubleSpinBox* targetSize_;
  QPushButton* setTargetSize_;
  QPushButton* clearTargetSize_;
  QSpinBox* marker_;
  QPushButton* setMarker_;
  QDoubleSpinBox* spacing_;
  QDoubleSpinBox* corner_;
  QPushButton* resample_;
  QDoubleSpinBox* gridSpacing_;
};

}  // namespace fm::ui
