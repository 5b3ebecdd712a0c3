#pragma once

#include <QMainWindow>
#include <QTimer>
#include <optional>
#include <vector>

#include "core/domain/domain_issue.h"
#include "core/domain/repair.h"
#include "core/io/geojson_format.h"
#include "ui/layers/mesh_layer.h"
#include "ui/stepper/stepper.h"

class QAction;
class QActionGroup;
class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;
class QUndoView;

namespace fm::ui {

class Autosave;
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
class VertexNumberLayer;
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

  // How a .geojson opened from now on is projected, without asking (the command line's
  // --projection); otherwise an interactive open asks, and one without a user takes the default.
  void setGeoJsonProjection(const GeoJsonOptions& options) { geoProjection_ = options; }

  // Each returns false and reports (dialog or stderr) on failure; the document is untouched.
  // Opening a .geojson asks how to project it (unless setGeoJsonProjection said); cancelling
  // that leaves the document as it was.
  bool openFile(const QString& path);
  bool saveTo(const QString& path);
  bool exportTo(const QString& path);
  // Meshes now on the calling thread (the command line's --mesh).
  bool meshNow();
  // Offers (ask) or takes (!ask) the newest document autosaved by an editor that did not close
  // properly; true when it was recovered (the document then holds it, modified).
  bool recoverCrashedSession(bool ask);
  Autosave& autosave() { return *autosave_; }
  // What the Display dock's "Colour by" shows.
  void setColouring(MeshLayer::Colouring colouring);

  // The mesh view alone, and the whole window.
  QImage viewImage();
  QImage windowImage();

  // Validation runs shortly after each edit; this runs it now.
  void validateNow();
  // Repairs the domain (repairDomain) as one undo step and lists what it changed in the
  // Problems dock; false (and a message) when there was nothing it could change.
  bool repair();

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
  // The docks at the default places and sizes for the window's size.
  void applyDefaultLayout();
  // The widest tab bar of the docks in `area` at its full width, 0 if none.
  int tabBarWidth(Qt::DockWidgetArea area) const;
  void readSettings(bool restoreLayout);
  void writeSettings();
  void saveLastOptions();

  bool maybeSave();
  // Keep / Discard / Cancel for a stepped mesh that ending the session would throw away.
  Stepper::Hooks::Answer askKeep(const QString& title, const QString& question);
  void newDocument();
  void openDialog();
  bool save();
  bool saveAsDialog();
  void exportDialog();
  void addRecentFile(const QString& path);
  void rebuildRecentMenu();
  void reportError(const QString& title, const QString& message);
  // After a modal dialog: the keys go to the view again.
  void focusView();
  // An error reported while the domain is not valid: its status line goes when the domain's
  // errors do.
  void reportDomainError(const QString& title, const QString& message);

  void updateTitle();
  void updateDomainStatus();
  void updateMeshStatus();
  void updateActions();
  void scheduleValidation();
  void showCursor(double x, double y);
  void zoomToTriangle(int triangle);
  void showIssue(const DomainIssue& issue);
  void showRepairChange(const RepairChange& change);
  void resampleSelection(double spacing, double cornerAngle);
  void resampleWholeBoundary(double spacing);

  Document* document_;
  Autosave* autosave_;
  VtkView* view_;
  GridLayer* gridLayer_;
  MeshLayer* meshLayer_;
  PartitionLayer* partitionLayer_;
  MarkerLayer* markerLayer_;
  BoundaryLayer* boundaryLayer_;
  VertexNumberLayer* vertexNumberLayer_;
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
  QLabel* hoverLabel_;  // the boundary vertex, segment or hole under the cursor
  QLabel* cursorLabel_;

  QTimer validationTimer_;
  std::vector<DomainIssue> issues_;
  // The status line's text when it names the domain's errors (empty otherwise).
  QString problemMessage_;
  bool interactive_ = true;
  std::optional<GeoJsonOptions> geoProjection_;
  bool modalWasActive_ = false;       // the focus was last in a modal dialog
  bool fittedBeforeSession_ = false;  // the view was fitted when the stepping session began
  bool restoreSettings_ = true;
  bool layoutRestored_ = false;  // a saved layout was restored
  bool layoutApplied_ = false;   // the first show has laid the docks out
  QByteArray defaultState_;
  // The colouring to return to when a partition animation ends.
  std::optional<MeshLayer::Colouring> colouringBeforePartition_;
};

}  // namespace fm::ui
