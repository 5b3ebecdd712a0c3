#pragma once

#include <QWidget>
#include <memory>

#include "core/pipeline/mesh_options.h"
#include "ui/document/mesh_failure.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QRadioButton;
class QSpinBox;

namespace fm::ui {

class Document;
class MeshJob;

// The Mesher dock: the algorithm and its options (they are the document's options), the Mesh
// and Cancel buttons and the progress of the run on the worker thread; Animate asks for the run
// played step by step on the Step controls. A finished run's mesh
// goes on the undo stack; a refused or failed run is explained in a message box. With a uniform
// h much finer than the boundary's segments it offers to resample the boundary to h first: the
// front starts from the boundary's edges as they are.
class MesherPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MesherPanel(Document& document, QWidget* parent = nullptr);

  MeshJob& job() { return *job_; }
  bool isMeshing() const;

 public slots:
  void startMeshing();
  void cancelMeshing();

 signals:
  void status(const QString& message);
  void meshingChanged(bool running);
  // A run on the document is about to start.
  void meshStarting();
  // A run was refused or failed; the window shows it (a message box when a user is there).
  void failed(const fm::ui::MeshFailure& failure);
  // The user asked to play the mesher step by step on the document (Animate).
  void animateRequested();
  // The user asked to resample every boundary chain to this spacing (the uniform h).
  void resampleBoundaryRequested(double spacing);

 private:
  void showOptions(const MeshOptions& options);
  void readOptions();
  void onFinished();
  void updateEnabled();
  void updateSizeAdvice();
  // The result line belongs to what it describes: a made mesh while the document shows it
  // (marked out of date when the domain has changed since), a refusal or failure while the
  // domain is the one it was about.
  void showResult(const QString& text, const std::shared_ptr<const TriMesh>& mesh = nullptr);
  void refreshResult();

  Document& document_;
  MeshJob* job_;
  QComboBox* algorithm_;
  QRadioButton* automaticSize_;
  QRadioButton* hybridSize_;  // af and dc: the hybrid's converged size field
  QRadioButton* uniformSize_;
  QDoubleSpinBox* sizeH_;
  QLabel* sizeLabel_;
  QCheckBox* cleanup_;
  QCheckBox* keepBoundary_;  // af and dc: the boundary's segments as given, not split to h
  QSpinBox* threads_;
  QLabel* threadsLabel_;
  QSpinBox* leafSize_;
  QLabel* leafSizeLabel_;
  QCheckBox* guarantee_;      // af and dc: refine to the angle bound after the front
  QDoubleSpinBox* minAngle_;  // Ruppert's angle bound, degrees
  QLabel* minAngleLabel_;
  QDoubleSpinBox* maxArea_;  // Ruppert's area bound; 0: none
  QLabel* maxAreaLabel_;
  // The hybrid's own options (its algorithm, or the front sized by its field).
  QDoubleSpinBox* hybridAreaFactor_;
  QLabel* hybridAreaFactorLabel_;
  QSpinBox* hybridSweeps_;
  QLabel* hybridSweepsLabel_;
  QSpinBox* hybridRounds_;
  QLabel* hybridRoundsLabel_;
  QPushButton* animateButton_;
  QPushButton* meshButton_;
  QPushButton* cancelButton_;
  QProgressBar* progress_;
  QLabel* result_;
  QString resultText_;
  std::weak_ptr<const TriMesh> resultMesh_;
  bool resultIsMesh_ = false;
  QWidget* sizeAdvice_;
  QLabel* sizeAdviceText_;
  bool updating_ = false;
};

}  // namespace fm::ui
