#pragma once

#include <QElapsedTimer>
#include <QImage>
#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <memory>
#include <vector>

#include "core/front/front_check.h"
#include "core/geometry/bbox.h"
#include "core/operation/step_timeline.h"
#include "core/pipeline/mesh_options.h"

class QAction;
class QDockWidget;
class QMainWindow;
class QMenu;
class QToolBar;

namespace fm {
class Front;
struct PartitionTree;
}  // namespace fm

namespace fm::ui {

class DebuggerPanel;
class Document;
class InsertionOverlayLayer;
class InspectorPanel;
class MeshLayer;
class PartitionLayer;
class StepController;
class StepLegendWidget;
class StepOverlayLayer;
class StepPanel;
class TeachingPanel;
class VtkView;

// The front stepper in the editor: step the advancing front one triangle at a time on the
// document's domain, a replayed CLI trace or a saved front state, and see why each triangle was
// chosen; or, when the document meshes by divide and conquer, animate its partition one event
// at a time (the cuts in order, each leaf filling in its colour, the merge zones last). It owns the
// StepController, the step overlay with its legend, the Step controls, Inspector, Teaching and
// Front debugger docks, the Step toolbar and menu, and the front checks that run after every step.
// The mesh shown while stepping is the operation's own, updated incrementally.
class Stepper : public QObject {
  Q_OBJECT

 public:
  // How the stepper reaches its window's dialogs and status line.
  struct Hooks {
    std::function<void(const QString& title, const QString& message)> reportError;
    std::function<void(const QString& message)> showStatus;
    std::function<bool()> maySave;  // false: the user kept the document (Cancel)
    // Asks whether to keep a stepped mesh that ending the session would throw away.
    enum class Answer { Keep, Discard, Cancel };
    std::function<Answer(const QString& title, const QString& question)> askKeep;
  };
  // Partition: the document's domain meshed by divide and conquer, one PartitionEvent a step.
  // Delaunay: the document's domain by constrained Delaunay or Ruppert, one point, segment or
  // the carving a step.
  enum class Source { None, Document, Trace, FrontState, Partition, Delaunay, Hybrid };

  Stepper(QMainWindow& window, Document& document, VtkView& view, MeshLayer& meshLayer,
          PartitionLayer& partitionLayer, Hooks hooks);
  ~Stepper() override;

  StepController& controller() { return *controller_; }
  StepOverlayLayer& overlay() { return *overlay_; }
  InsertionOverlayLayer& insertionOverlay() { return *insertionOverlay_; }
  StepLegendWidget& legend() { return *legend_; }
  InspectorPanel& inspector() { return *inspector_; }
  TeachingPanel& teaching() { return *teaching_; }
  DebuggerPanel& debugger() { return *debugger_; }
  StepPanel& panel() { return *panel_; }
  // The stepper's actions, by name (they are also the window's, for their shortcuts).
  struct Actions {
    QAction* step = nullptr;
    QAction* stepMany = nullptr;
    QAction* play = nullptr;
    QAction* back = nullptr;
    QAction* reset = nullptr;
    QAction* runToEnd = nullptr;
    QAction* exportStepImage = nullptr;
    QAction* exportFrames = nullptr;
    QAction* loadTrace = nullptr;
    QAction* saveFront = nullptr;
    QAction* loadFront = nullptr;
    QAction* keepMesh = nullptr;
    QAction* endStepping = nullptr;
    QAction* showLegend = nullptr;
    QAction* followStep = nullptr;
    QAction* showLabels = nullptr;
  };
  const Actions& actions() const { return actions_; }
  // Tabs the step controls beside the Mesher dock and the Inspector, Teaching and Front debugger
  // docks beside the Quality dock.
  void tabifyDocks(QDockWidget* mesherDock, QDockWidget* qualityDock);
  QToolBar* toolBar() const { return toolBar_; }
  const std::vector<QDockWidget*>& docks() const { return docks_; }
  void fillMenu(QMenu* menu);
  Source source() const { return source_; }

  // Sessions. Each returns false after reporting why. From the document: the advancing front,
  // or the divide-and-conquer partition when that is the document's algorithm.
  bool startFromDocument();
  bool startFromTrace(const QString& path);
  bool startFromFrontState(const QString& path);
  bool saveFrontState(const QString& path);
  void endSession();
  // End Stepping: a session that has made triangles asks first whether to keep them (Keep /
  // Discard / Cancel), as closing a modified document does. False: the session goes on.
  bool endSessionAsked();
  // Puts the stepped mesh (as far as it got) on the document's undo stack and ends the session.
  bool keepMesh();

  // The problems found in this session up to the current step.
  const std::vector<FrontProblem>& problems() const { return problems_; }
  void setHaltOnProblem(bool on);

  // The view with the legend and a caption of the current step.
  QImage stepImage();
  // The current step in plain words (the caption of stepImage, the status line's text).
  QString stepCaptionText() const;
  // Partition sessions: the cut tree of the run (null otherwise).
  const std::shared_ptr<const PartitionTree>& partitionTree() const { return partitionTree_; }
  // Frames of the run from step 0 to its end (or maxFrames), one every `every` steps, as
  // DIR/step_NNNNNN.png. Returns the number written, -1 after reporting a failure.
  int exportFrames(const QString& directory, int every, int maxFrames = 100000);

 signals:
  // A session is about to start and take the view (whatever else it showed ends first).
  void sessionStarting();
  void sessionChanged(bool active);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void createActions();
  void createDocks();
  void start(StepTimeline::Factory factory, Source source, const QString& what,
             const TimelineOptions& options = {});
  // A divide-and-conquer run of the document's domain (within bounds), animated event by event.
  void startPartition(StepTimeline::Factory factory, const BBox& bounds);
  void refreshPartition();
  void refreshDelaunay();
  // True when the session advances a front (the step overlay, its legend and labels).
  bool showsFront() const {
    return source_ != Source::Partition && source_ != Source::Delaunay && source_ != Source::Hybrid;
  }
  // The mesh and cut layers back on the document's mesh and cut tree.
  void restorePartitionLayers();
  bool ensureSession();
  bool check(const StepEvent& event);
  void recheckAfterSeek();
  void refresh();
  // "Follow the step": brings the current step's neighbourhood into view (zoom: at the
  // neighbourhood's zoom even when it is in view already).
  void followStep(bool zoom = false);
  // Shows or hides the step legend and keeps a fitted view clear of it.
  void updateLegend();
  void updateActions();
  // Between sessions the Teaching dock shows the pseudo-code of the algorithm the document
  // meshes with, so what Step would start is explained before the first step.
  void showIdleTeaching();
  const Front* currentFront() const;
  DirectedEdge queueHead();
  void showProblem(int index);
  void exportStepDialog();
  void exportFramesDialog();
  void loadTraceDialog();
  void saveFrontDialog();
  void loadFrontDialog();

  QMainWindow& window_;
  Document& document_;
  VtkView& view_;
  MeshLayer& meshLayer_;
  PartitionLayer& partitionLayer_;
  Hooks hooks_;
  StepController* controller_;
  StepOverlayLayer* overlay_;
  InsertionOverlayLayer* insertionOverlay_;
  double delaunayMinAngle_ = 0.0;  // the angle bound of a Ruppert session (its explanations)
  StepLegendWidget* legend_;
  StepPanel* panel_ = nullptr;
  InspectorPanel* inspector_ = nullptr;
  TeachingPanel* teaching_ = nullptr;
  DebuggerPanel* debugger_ = nullptr;
  QToolBar* toolBar_ = nullptr;
  std::vector<QDockWidget*> docks_;
  Actions actions_;

  Source source_ = Source::None;
  std::shared_ptr<const PartitionTree> partitionTree_;
  QString sourceName_;
  std::vector<FrontProblem> problems_;
  std::int64_t checkedUpTo_ = 0;    // the steps whose problems are in problems_
  std::int64_t teachingStep_ = -1;  // the step the Inspector and Teaching docks show
  bool seeking_ = false;
  static constexpr int kDockRefreshMs = 100;
  QElapsedTimer dockClock_;  // since the Inspector and Teaching docks last showed a step
  QTimer dockTimer_;         // a skipped step reaches the docks by this, if no frame comes first
  bool closing_ = false;     // the session ends because of our own document change
};

}  // namespace fm::ui
