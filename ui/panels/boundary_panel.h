#pragma once

#include <QWidget>

class QAction;
class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QRadioButton;
class QSpinBox;

namespace fm::ui {

class BoundaryEditor;
class Document;

// The Boundary dock: what is selected, its target size and marker, resampling of the selected
// loops, their simplification (Douglas-Peucker within a tolerance), and the snapping grid.
class BoundaryPanel : public QWidget {
  Q_OBJECT

 public:
  BoundaryPanel(Document& document, BoundaryEditor& editor, QAction* snapAction,
                QWidget* parent = nullptr);

  void setGridSpacing(double spacing);
  double resampleSpacing() const;
  double cornerAngle() const;

 public slots:
  // Simplifies the selected loops or all of them by the dock's tolerance and keep-angle, as one
  // undo step, and says how many vertices went; false (and failed()) when nothing can be done.
  bool simplify();

 signals:
  void gridSpacingChanged(double spacing);
  void resampleRequested(double spacing, double cornerAngleDegrees);
  void status(const QString& text);
  void failed(const QString& title, const QString& message);

 private:
  void updateFromSelection();
  // A tolerance the user has not set follows the domain's size.
  void suggestTolerance();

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
  QDoubleSpinBox* tolerance_;
  QDoubleSpinBox* keepAngle_;
  QRadioButton* selectedLoops_;
  QRadioButton* allLoops_;
  QPushButton* simplify_;
  QLabel* simplifyReport_;
  bool toleranceEdited_ = false;
  QDoubleSpinBox* gridSpacing_;
};

}  // namespace fm::ui
