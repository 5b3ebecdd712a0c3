#pragma once

#include <QStringList>
#include <QWidget>
#include <optional>

#include "core/mesh/tri_mesh.h"
#include "core/operation/step_event.h"
#include "ui/stepper/front_step_phase.h"

class QLabel;
class QListWidget;
class QPushButton;

namespace fm::ui {

class StepTextBox;

// The Teaching dock: the advancing front's pseudo-code (resources/teaching/advancing_front.txt)
// with the line of the current phase lit and the other phases the step went through tinted, and
// the step in plain words. "Previous/Next phase" walks through the current step one phase at a
// time; the view follows (phaseChanged). A divide-and-conquer run shows its own pseudo-code
// (divide_and_conquer.txt) with the lines of the current event's kind lit, and a Delaunay run
// its own (delaunay.txt) with the lines of the step's kind lit, and a hybrid run its own
// (hybrid.txt) with the lines of the step's phase lit.
class TeachingPanel : public QWidget {
  Q_OBJECT

 public:
  explicit TeachingPanel(QWidget* parent = nullptr);

  // A new step: shown whole (its last phase lit), its explanation in full.
  void showStep(const FrontStep* step, const TriMesh* mesh);
  // A divide-and-conquer event (nullptr before the first): its lines of the partition's code
  // lit, the explanation the given plain text.
  void showPartitionEvent(const PartitionEvent* event, const QString& text);
  // A constrained Delaunay or Ruppert step (an InsertionStep, a SegmentRecovery, the carving
  // step; monostate before the first): the lines of its kind lit (delaunay.txt).
  void showDelaunayStep(const StepEvent& event, bool started, const QString& text);
  // A front-Delaunay hybrid step: the lines of its phase lit (hybrid.txt; "triangulate",
  // "insert", "smooth", "reconnect"; empty: none, before the first step).
  void showHybridStep(const QString& phaseTag, const QString& text);
  StepPhase phase() const { return phase_; }
  QString explanation() const;
  // The lines lit for the current phase (0-based rows of the pseudo-code list).
  std::vector<int> litLines() const;

 public slots:
  void nextPhase();
  void previousPhase();

 signals:
  void phaseChanged(fm::ui::StepPhase phase);

 private:
  // The code shown: one line per row, each with the tag of its "@tag" prefix (empty if none).
  struct Listing {
    QStringList lines;
    QStringList tags;
  };
  static Listing load(const QString& resource);
  void showListing(const Listing& listing);
  // An event-driven listing (partition, Delaunay): the lines tagged `tag` lit, no phases.
  void showEvent(const Listing& listing, const QString& tag, const QString& text);
  void setPhase(StepPhase phase, bool whole);
  void paint();

  Listing frontCode_;
  Listing partitionCode_;
  Listing delaunayCode_;
  Listing hybridCode_;
  const Listing* shown_ = nullptr;
  QString eventTag_;  // the current event's tag, while an event-driven listing is shown
  QListWidget* code_;
  StepTextBox* explanation_;
  QPushButton* previous_;
  QPushButton* next_;
  std::optional<FrontStep> step_;
  const TriMesh* mesh_ = nullptr;
  StepPhase phase_ = StepPhase::UpdateFront;
  bool whole_ = true;  // the step shown whole, not one phase
};

}  // namespace fm::ui
