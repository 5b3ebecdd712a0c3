#pragma once

#include <QMainWindow>
#include <QTimer>
#include <optional>
#include <vector>

#include "core/domain/domain_issue.h"
#include "ui/layers/mesh_layer.h"

class QAction;
class QActionGroup;
class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;
class QUndoView;

namespace fm::ui {

class BoundaryEditor;
class ElidedLabel;
class BoundaryLayer;
class BoundaryPanel;
class Document;
class GridLayer;
class ImproveDisplay;
class ImprovePanel;
class MarkerLayer;
class MesherPanel;
class PartitionLayer;
class ProblemsPanel;
class QualityPanel;
class Stepper;
class ToolOverlayLayer;
class VtkView;

// The editor window: the mesh view in the middle, tools on the left, the Boundary, Display,
// History and Problems docks on the left, Mesher and Quality on the right.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // restoreSettings = false keeps the default layout and options (reproducible screenshots).
  explicit MainWindow(bool restoreSettings = true, QWidget* parent = nullptr);
  ~MainWindow() override;

  Document& document() { return *document_; }
  VtkView& view() { return *view_; }
  BoundaryEditor& editor() { return *editor_; }
  MeshLayer& meshLayer() { return *meshLayer_; }
  PartitionLayer& partitionLayer() { return *partitionLayer_; }
  BoundaryLayer& boundaryLayer() { return *boundaryLayer_; }
  MesherPanel& mesherPanel() { return *mesherPanel_; }
  QualityPanel& qualityPanel() { return *qualityPanel_; }
  ImprovePanel& improvePanel() { return *improvePanel_; }
  ImproveDisplay& improveDisplay() { return *improveDisplay_; }
  ProblemsPanel& problemsPanel() { return *problemsPanel_; }
  Stepper& stepper() { return *stepper_; }
  const std::vector<DomainIssue>& issues() const { return issues_; }
  QAction* action(const QString& objectName) const;

  // Without a GUI user (the command line, tests) failures are printed, not shown in dialogs.
  void setInteractive(bool interactive) { interactive_ = interactive; }

  // Each returns false and reports (dialog or stderr) on failure; the document is untouched.
  bool openFile(const QString& path);
  bool saveTo(const QString& path);
  bool exportTo(const QString& path);
  // Meshes now on the calling thread (the command line's --mesh).
  bool meshNow();
  // What the Display dock's "Colour by" shows.
  void setColouring(MeshLayer::Colouring colouring);

  // The mesh view alone, and the whole window.
  QImage viewImage();
  QImage windowImage();

  // Validation runs shortly after each edit; this runs it now.
  void validateNow();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  void createLayers();
  void createActions();
  void createFileActions();
  void createEditActions();
  void createToolActions();
  void createViewActions();
  void createMeshActions();
  void createMenus();
  void createToolBars();
  void createDocks();
  void createStatusBar();
  void connectDocument();
  void connectStepper();
  void readSettings(bool restoreLayout);
  void writeSettings();
  void saveLastOptions();

  bool maybeSave();
  void newDocument();
  void openDialog();
  bool save();
  bool saveAsDialog();
  void exportDialog();
  void addRecentFile(const QString& path);
  void rebuildRecentMenu();
  void reportError(const QString& title, const QString& message);

  void updateTitle();
  void updateDomainStatus();
  void updateMeshStatus();
  void updateActions();
  void scheduleValidation();
  void showCursor(double x, double y);
  void zoomToTriangle(int triangle);
  void showIssue(const DomainIssue& issue);
  void resampleSelection(double spacing, double cornerAngle);
  void resampleWholeBoundary(double spacing);

  Document* document_;
  VtkView* view_;
  GridLayer* gridLayer_;
  MeshLayer* meshLayer_;
  PartitionLayer* partitionLayer_;
  MarkerLayer* markerLayer_;
  BoundaryLayer* boundaryLayer_;
  ToolOverlayLayer* overlayLayer_;
  BoundaryEditor* editor_;
  MesherPanel* mesherPanel_;
  QualityPanel* qualityPanel_;
  ImprovePanel* improvePanel_;
  ImproveDisplay* improveDisplay_;
  ProblemsPanel* problemsPanel_;
  BoundaryPanel* boundaryPanel_;
  Stepper* stepper_;
  QUndoView* undoView_;
  struct Docks {
    QDockWidget* boundary = nullptr;
    QDockWidget* display = nullptr;
    QDockWidget* history = nullptr;
    QDockWidget* problems = nullptr;
    QDockWidget* mesher = nullptr;
    QDockWidget* quality = nullptr;
    QDockWidget* improve = nullptr;
  } docks_;

  QActionGroup* toolGroup_;
  QMenu* recentMenu_;
  QMenu* viewMenu_;
  QComboBox* colouringBox_ = nullptr;
  ElidedLabel* messageLabel_;
  ElidedLabel* problemLabel_;
  QLabel* domainLabel_;
  QLabel* meshLabel_;
  QLabel* cursorLabel_;

  QTimer validationTimer_;
  std::vector<DomainIssue> issues_;
  bool interactive_ = true;
  bool restoreSettings_ = true;
  bool layoutRestored_ = false;
  // The colouring to return to when a partition animation ends.
  std::optional<MeshLayer::Colouring> colouringBeforePartition_;
};

}  // namespace fm::ui
