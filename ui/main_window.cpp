#include "ui/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTabBar>
#include <QToolBar>
#include <QUndoView>
#include <QVBoxLayout>
#include <QWindow>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "core/domain/repair.h"
#include "core/domain/validate.h"
#include "core/pipeline/mesh_pipeline.h"
#include "core/quality/quality_stats.h"
#include "ui/compare/compare_window.h"
#include "ui/document/autosave.h"
#include "ui/document/document.h"
#include "ui/document/document_commands.h"
#include "ui/document/document_io.h"
#include "ui/document/mesh_failure.h"
#include "ui/editor/boundary_editor.h"
#include "ui/editor/domain_edits.h"
#include "ui/editor/domain_pick.h"
#include "ui/editor/pick_text.h"
#include "ui/help/help_dialogs.h"
#include "ui/layers/boundary_layer.h"
#include "ui/layers/grid_layer.h"
#include "ui/layers/marker_layer.h"
#include "ui/layers/mesh_layer.h"
#include "ui/layers/partition_layer.h"
#include "ui/layers/tool_overlay_layer.h"
#include "ui/layers/vertex_number_layer.h"
#include "ui/panels/boundary_panel.h"
#include "ui/panels/dock_tab_titles.h"
#include "ui/panels/elided_label.h"
#include "ui/panels/mesher_panel.h"
#include "ui/panels/panel_dock.h"
#include "ui/panels/problems_panel.h"
#include "ui/panels/projection_dialog.h"
#include "ui/panels/quality_panel.h"
#include "ui/stepper/improve_display.h"
#include "ui/stepper/improve_panel.h"
#include "ui/stepper/step_controller.h"
#include "ui/stepper/stepper.h"
#include "ui/style/actions.h"
#include "ui/style/quality_colours.h"
#include "ui/view/coordinate_text.h"
#include "ui/view/vtk_view.h"

// The icons live in the static frontmesh_ui library, whose resource initialiser the linker
// would drop unless something refers to it.
static void initResources() {
  Q_INIT_RESOURCE(frontmesh);
}

namespace fm::ui {

namespace {

constexpr int kMaxRecentFiles = 10;
constexpr int kValidationDelayMs = 60;
constexpr QSize kDefaultWindowSize(1480, 920);
// The default layout keeps at least this share of the window's width for the view.
constexpr double kLeastViewShare = 0.4;
constexpr double kEditorMinAngle = 28.0;

MeshOptions readOptions(QSettings& settings) {
  MeshOptions options;
  settings.beginGroup("mesher");
  if (auto a = parseAlgorithm(settings.value("algorithm").toString().toStdString()))
    options.algorithm = *a;
  options.size.automatic = settings.value("automatic", options.size.automatic).toBool();
  options.size.h = settings.value("h", options.size.h).toDouble();
  options.cleanup = settings.value("cleanup", options.cleanup).toBool();
  options.keepBoundary = settings.value("keepBoundary", options.keepBoundary).toBool();
  options.threads = settings.value("threads", options.threads).toInt();
  // The editor's angle bound starts at 28 degrees, for Ruppert and the front's guarantee alike.
  options.delaunay.minAngle = settings.value("minAngle", kEditorMinAngle).toDouble();
  options.delaunay.maxArea = settings.value("maxArea", 0.0).toDouble();
  options.minAngleGuarantee = settings.value("guarantee", false).toBool();
  settings.endGroup();
  return options;
}

}  // namespace

MainWindow::MainWindow(bool restoreSettings, QWidget* parent)
    : QMainWindow(parent),
      document_(new Document(this)),
      autosave_(new Autosave(*document_, Autosave::defaultDirectory(),
                             Autosave::defaultIntervalMs(), this)),
      restoreSettings_(restoreSettings) {
  initResources();
  setObjectName("mainWindow");
  setWindowIcon(icon("frontmesh"));
  setAcceptDrops(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
  setDocumentMode(true);
  new DockTabTitles(*this);

  view_ = new VtkView(this);
  view_->setObjectName("meshView");
  setCentralWidget(view_);
  createLayers();
  editor_ = new BoundaryEditor(*document_, *view_, *overlayLayer_, this);
  view_->setTool(editor_);

  createActions();
  createDocks();
  stepper_ = new Stepper(
      *this, *document_, *view_, *meshLayer_, *partitionLayer_,
      {[this](const QString& title, const QString& message) { reportDomainError(title, message); },
       [this](const QString& message) { messageLabel_->setFullText(message); },
       [this] { return maybeSave(); },
       [this](const QString& title, const QString& question) { return askKeep(title, question); }});
  stepper_->tabifyDocks(docks_.mesher, docks_.quality);
  createMenus();
  createToolBars();
  createStatusBar();
  connectDocument();
  connectStepper();
  connect(autosave_, &Autosave::failed, this,
          [this](const QString& message) { messageLabel_->setFullText(message); });

  // After a modal dialog (a message, a file dialog, help), the keys go to the view again.
  connect(qApp, &QGuiApplication::focusWindowChanged, this, [this](QWindow* window) {
    if (window && window == windowHandle() && modalWasActive_) focusView();
    modalWasActive_ = window && window != windowHandle() && QApplication::activeModalWidget();
  });
  validationTimer_.setSingleShot(true);
  validationTimer_.setInterval(kValidationDelayMs);
  connect(&validationTimer_, &QTimer::timeout, this, &MainWindow::validateNow);

  resize(kDefaultWindowSize);
  // The layout to fall back on when a restored one leaves the view too little room.
  defaultState_ = saveState();
  readSettings(restoreSettings);
  updateTitle();
  updateDomainStatus();
  updateMeshStatus();
  updateActions();
  messageLabel_->setFullText(BoundaryEditor::toolHint(editor_->tool()));
}

MainWindow::~MainWindow() = default;

QAction* MainWindow::action(const QString& objectName) const {
  return findChild<QAction*>(objectName);
}

// --- construction ----------------------------------------------------------------------------

void MainWindow::createLayers() {
  gridLayer_ = new GridLayer(this);
  meshLayer_ = new MeshLayer(this);
  partitionLayer_ = new PartitionLayer(this);
  markerLayer_ = new MarkerLayer(this);
  boundaryLayer_ = new BoundaryLayer(this);
  // The layers draw the document's domain and are told how it changed.
  markerLayer_->setDomain(document_->domain());
  boundaryLayer_->setDomain(document_->domain());
  connect(document_, &Document::domainChanged, boundaryLayer_, &BoundaryLayer::domainChanged);
  connect(document_, &Document::verticesMoved, boundaryLayer_, &BoundaryLayer::verticesMoved);
  connect(document_, &Document::targetSizesChanged, boundaryLayer_,
          &BoundaryLayer::targetSizesChanged);
  connect(document_, &Document::domainChanged, markerLayer_, &MarkerLayer::domainChanged);
  connect(document_, &Document::verticesMoved, markerLayer_, &MarkerLayer::domainChanged);
  vertexNumberLayer_ = new VertexNumberLayer(this);
  vertexNumberLayer_->setDomain(document_->domain());
  connect(document_, &Document::domainChanged, vertexNumberLayer_,
          &VertexNumberLayer::domainChanged);
  connect(document_, &Document::verticesMoved, vertexNumberLayer_,
          &VertexNumberLayer::domainChanged);
  overlayLayer_ = new ToolOverlayLayer(this);
  gridLayer_->setVisible(false);
  markerLayer_->setVisible(false);
  for (ViewLayer* layer :
       std::initializer_list<ViewLayer*>{gridLayer_, meshLayer_, partitionLayer_, markerLayer_,
                                         boundaryLayer_, vertexNumberLayer_, overlayLayer_})
    view_->addLayer(layer);
}

void MainWindow::createActions() {
  createFileActions();
  createEditActions();
  createToolActions();
  createViewActions();
  createMeshActions();
}

void MainWindow::createFileActions() {
  auto* newAction = makeAction(this, "actionNew", tr("&New"), "new", QKeySequence::New,
                               tr("Start an empty domain"));
  connect(newAction, &QAction::triggered, this, &MainWindow::newDocument);
  auto* open = makeAction(this, "actionOpen", tr("&Open\u2026"), "open", QKeySequence::Open,
                          tr("Open a domain, mesh, outline (GeoJSON, SVG) or project"));
  connect(open, &QAction::triggered, this, &MainWindow::openDialog);
  auto* saveAction = makeAction(this, "actionSave", tr("&Save"), "save", QKeySequence::Save,
                                tr("Save the project"));
  connect(saveAction, &QAction::triggered, this, &MainWindow::save);
  auto* saveAs = makeAction(this, "actionSaveAs", tr("Save &As\u2026"), "save-as",
                            QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S),
                            tr("Save the project under a new name"));
  connect(saveAs, &QAction::triggered, this, &MainWindow::saveAsDialog);
  auto* exportAction = makeAction(
      this, "actionExport", tr("&Export\u2026"), "export", QKeySequence(Qt::CTRL | Qt::Key_E),
      tr("Export the mesh or the domain (.vtu, .msh, .ele, .poly, .svg, .png)"));
  connect(exportAction, &QAction::triggered, this, &MainWindow::exportDialog);
  auto* quit = makeAction(this, "actionQuit", tr("&Quit"), nullptr, QKeySequence::Quit, {});
  connect(quit, &QAction::triggered, this, &QWidget::close);
}

void MainWindow::createEditActions() {
  QUndoStack* stack = document_->undoStack();
  QAction* undo = stack->createUndoAction(this, tr("&Undo"));
  undo->setObjectName("actionUndo");
  undo->setIcon(icon("undo"));
  undo->setShortcut(QKeySequence::Undo);
  undo->setToolTip(tr("Undo (%1)").arg(undo->shortcut().toString(QKeySequence::NativeText)));
  addAction(undo);
  QAction* redo = stack->createRedoAction(this, tr("&Redo"));
  redo->setObjectName("actionRedo");
  redo->setIcon(icon("redo"));
  redo->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)});
  redo->setToolTip(
      tr("Redo (%1)").arg(QKeySequence(QKeySequence::Redo).toString(QKeySequence::NativeText)));
  addAction(redo);
  auto* selectAll =
      makeAction(this, "actionSelectAll", tr("Select &All"), "select-all", QKeySequence::SelectAll,
                 tr("Select every vertex, segment and hole point"));
  connect(selectAll, &QAction::triggered, editor_, &BoundaryEditor::selectAll);
  auto* del = makeAction(this, "actionDelete", tr("&Delete"), "delete", QKeySequence::Delete,
                         tr("Delete the selection; a deleted loop vertex joins its neighbours"));
  connect(del, &QAction::triggered, editor_, &BoundaryEditor::deleteSelection);
  auto* delLoop = makeAction(this, "actionDeleteLoop", tr("Delete &Loop"), "delete-loop",
                             QKeySequence(Qt::SHIFT | Qt::Key_Delete),
                             tr("Delete the whole loops the selection touches, with their holes"));
  connect(delLoop, &QAction::triggered, editor_, &BoundaryEditor::deleteSelectedChains);
  auto* repairAction = makeAction(
      this, "actionRepair", tr("&Repair Domain"), nullptr, QKeySequence(Qt::CTRL | Qt::Key_R),
      tr("Fix the domain's errors as one undo step: merge duplicate vertices, remove zero-length "
         "segments and spikes, split crossing segments, merge overlapping runs"));
  repairAction->setIconText(tr("Repair"));
  repairAction->setEnabled(false);
  connect(repairAction, &QAction::triggered, this, &MainWindow::repair);
}

void MainWindow::createToolActions() {
  toolGroup_ = new QActionGroup(this);
  struct ToolSpec {
    BoundaryEditor::Tool tool;
    const char* name;
    QString text;
    const char* iconName;
    Qt::Key key;
    QString tip;
  };
  const ToolSpec tools[] = {
      {BoundaryEditor::Tool::Select, "actionToolSelect", tr("&Select"), "select", Qt::Key_S,
       tr("Select and move vertices, segments and holes")},
      {BoundaryEditor::Tool::DrawOuter, "actionToolOuter", tr("Draw &Outer Boundary"), "draw-outer",
       Qt::Key_O, tr("Draw the outer boundary loop")},
      {BoundaryEditor::Tool::DrawHole, "actionToolHole", tr("Draw &Hole"), "draw-hole", Qt::Key_H,
       tr("Draw a hole loop")},
      {BoundaryEditor::Tool::DrawConstraint, "actionToolConstraint", tr("Draw &Constraint"),
       "draw-constraint", Qt::Key_C, tr("Draw interior constraint segments")},
      {BoundaryEditor::Tool::InsertVertex, "actionToolInsert", tr("&Insert Vertex"),
       "insert-vertex", Qt::Key_I, tr("Insert a vertex on a segment")},
      {BoundaryEditor::Tool::SelectTriangles, "actionToolSelectTriangles", tr("Select &Triangles"),
       "select-triangles", Qt::Key_T,
       tr("Select mesh triangles by a box or a click, to refine them")},
  };
  for (const ToolSpec& spec : tools) {
    auto* a =
        makeAction(this, spec.name, spec.text, spec.iconName, QKeySequence(spec.key), spec.tip);
    a->setCheckable(true);
    a->setData(static_cast<int>(spec.tool));
    toolGroup_->addAction(a);
    connect(a, &QAction::triggered, this, [this, tool = spec.tool] { editor_->setTool(tool); });
  }
  action("actionToolSelect")->setChecked(true);
  connect(editor_, &BoundaryEditor::toolChanged, this, [this](BoundaryEditor::Tool tool) {
    for (QAction* a : toolGroup_->actions())
      if (a->data().toInt() == static_cast<int>(tool)) a->setChecked(true);
  });
  auto* snap = makeAction(this, "actionSnap", tr("Snap to &Grid"), "snap-grid",
                          QKeySequence(Qt::Key_G), tr("Snap placed and moved points to the grid"));
  snap->setCheckable(true);
  connect(snap, &QAction::toggled, this, [this](bool on) {
    editor_->setSnapToGrid(on);
    gridLayer_->setVisible(on);
    if (QAction* grid = action("actionShowGrid")) grid->setChecked(on);
  });
}

void MainWindow::createViewActions() {
  auto* fit = makeAction(this, "actionFit", tr("&Fit to Data"), "fit", QKeySequence(Qt::Key_F),
                         tr("Show everything"));
  connect(fit, &QAction::triggered, view_, &VtkView::fitToData);
  auto* zoomIn =
      makeAction(this, "actionZoomIn", tr("Zoom &In"), "zoom-in", QKeySequence::ZoomIn, {});
  connect(zoomIn, &QAction::triggered, view_, &VtkView::zoomIn);
  auto* zoomOut =
      makeAction(this, "actionZoomOut", tr("Zoom &Out"), "zoom-out", QKeySequence::ZoomOut, {});
  connect(zoomOut, &QAction::triggered, view_, &VtkView::zoomOut);
  auto* compare = makeAction(this, "actionCompare", tr("&Compare\u2026"), nullptr, {},
                             tr("Mesh the domain with two meshers side by side"));
  connect(compare, &QAction::triggered, this, [this] { CompareWindow::showFor(*document_, this); });

  auto bindLayer = [this](QAction* a, auto apply) {
    connect(a, &QAction::toggled, this, apply);
    return a;
  };
  bindLayer(makeToggle(this, "actionShowMesh", tr("&Mesh"), true, tr("Show the mesh's triangles")),
            [this](bool on) { meshLayer_->setVisible(on); });
  bindLayer(makeToggle(this, "actionShowEdges", tr("Mesh &Edges"), true,
                       tr("Draw the triangles' edges (hidden when too dense to see)")),
            [this](bool on) { meshLayer_->setEdgesVisible(on); });
  bindLayer(makeToggle(this, "actionShowMeshVertices", tr("Mesh &Vertices"), false,
                       tr("Draw the mesh's vertices (when zoomed in enough)")),
            [this](bool on) { meshLayer_->setVerticesVisible(on); });
  bindLayer(makeToggle(this, "actionShowColourBar", tr("&Colour Bar"), true,
                       tr("Show the quality colour scale or the partition legend")),
            [this](bool on) { meshLayer_->setColourBarVisible(on); });
  auto* cuts = bindLayer(makeToggle(this, "actionShowPartitionCuts", tr("Partition &Cuts"), true,
                                    tr("Draw the cut lines of a divide-and-conquer mesh")),
                         [this](bool on) { partitionLayer_->setVisible(on); });
  cuts->setEnabled(false);
  bindLayer(makeToggle(this, "actionShowBoundary", tr("&Boundary"), true,
                       tr("Show the domain's segments, vertices and holes")),
            [this](bool on) { boundaryLayer_->setVisible(on); });
  bindLayer(makeToggle(this, "actionShowBoundaryVertices", tr("Boundary V&ertices"), true,
                       tr("Show the domain's vertices")),
            [this](bool on) { boundaryLayer_->setVerticesVisible(on); });
  bindLayer(makeToggle(this, "actionShowVertexNumbers", tr("Vertex &Numbers"), false,
                       tr("Label the boundary's vertices with their numbers in the file, once "
                          "the view is zoomed in to a few hundred of them")),
            [this](bool on) { vertexNumberLayer_->setVisible(on); });
  bindLayer(makeToggle(this, "actionShowTargetSizes", tr("&Target Sizes"), true,
                       tr("Show per-vertex target sizes as circles of that diameter")),
            [this](bool on) { boundaryLayer_->setTargetSizesVisible(on); });
  bindLayer(makeToggle(this, "actionShowMarkers", tr("Boundary Mar&kers"), false,
                       tr("Colour segments by boundary marker and label them")),
            [this](bool on) { markerLayer_->setVisible(on); });
  bindLayer(makeToggle(this, "actionShowGrid", tr("&Grid"), false, tr("Show the snapping grid")),
            [this](bool on) { gridLayer_->setVisible(on); });
}

void MainWindow::createMeshActions() {
  makeAction(this, "actionMesh", tr("&Mesh"), "mesh", QKeySequence(Qt::CTRL | Qt::Key_M),
             tr("Mesh the domain with the Mesher dock's options"));
  makeAction(this, "actionCancelMesh", tr("&Cancel Meshing"), "cancel",
             QKeySequence(Qt::CTRL | Qt::Key_Period), tr("Stop the running mesher"));
  auto* clear = makeAction(this, "actionClearMesh", tr("C&lear Mesh"), "clear-mesh", {},
                           tr("Remove the mesh (undoable)"));
  connect(clear, &QAction::triggered, this, [this] {
    if (document_->mesh())
      document_->undoStack()->push(
          new SetMeshCommand(*document_, tr("Clear mesh"), nullptr, nullptr));
  });
  auto* refine = makeAction(this, "actionRefine", tr("&Refine Selected Triangles"), "refine", {},
                            tr("Refine the triangles selected in the view or the Quality "
                               "dock's histogram, by the dock's method (one undo step)"));
  refine->setEnabled(false);
}

void MainWindow::createDocks() {
  auto makeDock = [this](const QString& objectName, const QString& title, QWidget* content,
                         Qt::DockWidgetArea area) {
    return addPanelDock(*this, objectName, title, content, area);
  };

  boundaryPanel_ = new BoundaryPanel(*document_, *editor_, action("actionSnap"));
  connect(boundaryPanel_, &BoundaryPanel::gridSpacingChanged, gridLayer_, &GridLayer::setSpacing);
  connect(boundaryPanel_, &BoundaryPanel::resampleRequested, this, &MainWindow::resampleSelection);
  connect(boundaryPanel_, &BoundaryPanel::failed, this, &MainWindow::reportError);
  connect(boundaryPanel_, &BoundaryPanel::status, this,
          [this](const QString& text) { messageLabel_->setFullText(text); });
  docks_.boundary =
      makeDock("boundaryDock", tr("Boundary"), boundaryPanel_, Qt::LeftDockWidgetArea);

  // Display: the layer toggles as check boxes, and how to colour the mesh.
  auto* display = new QWidget;
  auto* displayLayout = new QVBoxLayout(display);
  colouringBox_ = new QComboBox;
  colouringBox_->setObjectName("colouringBox");
  colouringBox_->addItem(tr("Quality"), static_cast<int>(MeshLayer::Colouring::Quality));
  colouringBox_->addItem(tr("Flat"), static_cast<int>(MeshLayer::Colouring::Flat));
  colouringBox_->addItem(tr("Partition"), static_cast<int>(MeshLayer::Colouring::Partition));
  colouringBox_->setToolTip(
      tr("Colour the triangles by the Quality dock's metric, not at all, or "
         "by the divide-and-conquer partition (or region tag) that made "
         "them"));
  connect(colouringBox_, &QComboBox::currentIndexChanged, this, [this] {
    meshLayer_->setColouring(
        static_cast<MeshLayer::Colouring>(colouringBox_->currentData().toInt()));
    // The colour bar or the legend may have come or gone: keep a fitted view clear of them.
    if (view_->isFitted()) view_->fitToData();
  });
  auto* colourRow = new QFormLayout;
  colourRow->addRow(tr("Colour by"), colouringBox_);
  displayLayout->addLayout(colourRow);
  for (const char* name : {"actionShowMesh", "actionShowEdges", "actionShowMeshVertices",
                           "actionShowColourBar", "actionShowPartitionCuts", "actionShowBoundary",
                           "actionShowBoundaryVertices", "actionShowVertexNumbers",
                           "actionShowTargetSizes", "actionShowMarkers", "actionShowGrid"}) {
    QAction* a = action(name);
    auto* box = new QCheckBox(QString(a->text()).remove('&'));
    box->setToolTip(a->toolTip());
    box->setChecked(a->isChecked());
    box->setEnabled(a->isEnabled());
    connect(a, &QAction::changed, box, [a, box] { box->setEnabled(a->isEnabled()); });
    connect(box, &QCheckBox::toggled, a, &QAction::setChecked);
    connect(a, &QAction::toggled, box, &QCheckBox::setChecked);
    displayLayout->addWidget(box);
  }
  displayLayout->addStretch(1);
  docks_.display = makeDock("displayDock", tr("Display"), display, Qt::LeftDockWidgetArea);

  undoView_ = new QUndoView(document_->undoStack());
  undoView_->setEmptyLabel(tr("<opened>"));
  undoView_->setObjectName("undoView");
  docks_.history = makeDock("historyDock", tr("History"), undoView_, Qt::LeftDockWidgetArea);

  problemsPanel_ = new ProblemsPanel(action("actionRepair"));
  connect(problemsPanel_, &ProblemsPanel::issueActivated, this, &MainWindow::showIssue);
  connect(problemsPanel_, &ProblemsPanel::repairChangeActivated, this,
          &MainWindow::showRepairChange);
  docks_.problems =
      makeDock("problemsDock", tr("Problems"), problemsPanel_, Qt::LeftDockWidgetArea);

  mesherPanel_ = new MesherPanel(*document_);
  connect(mesherPanel_, &MesherPanel::status, this,
          [this](const QString& text) { messageLabel_->setFullText(text); });
  connect(mesherPanel_, &MesherPanel::meshingChanged, this, [this] { updateActions(); });
  connect(mesherPanel_, &MesherPanel::failed, this, [this](const MeshFailure& failure) {
    reportDomainError(failure.title, failure.message);
  });
  connect(mesherPanel_, &MesherPanel::resampleBoundaryRequested, this,
          &MainWindow::resampleWholeBoundary);
  // A mesher that brings the editor down takes no unsaved work with it.
  connect(mesherPanel_, &MesherPanel::meshStarting, autosave_, &Autosave::saveInBackground);
  connect(action("actionMesh"), &QAction::triggered, mesherPanel_, &MesherPanel::startMeshing);
  connect(action("actionCancelMesh"), &QAction::triggered, mesherPanel_,
          &MesherPanel::cancelMeshing);
  docks_.mesher = makeDock("mesherDock", tr("Mesher"), mesherPanel_, Qt::RightDockWidgetArea);

  qualityPanel_ = new QualityPanel(*document_);
  connect(qualityPanel_, &QualityPanel::metricChanged, meshLayer_, &MeshLayer::setMetric);
  connect(qualityPanel_, &QualityPanel::highlightRequested, this,
          [this](const std::vector<int>& triangles, const QString& text) {
            meshLayer_->setHighlight(triangles);
            if (!text.isEmpty()) messageLabel_->setFullText(text);
          });
  connect(qualityPanel_, &QualityPanel::zoomToTriangleRequested, this, &MainWindow::zoomToTriangle);
  connect(qualityPanel_, &QualityPanel::status, this,
          [this](const QString& text) { messageLabel_->setFullText(text); });
  connect(qualityPanel_, &QualityPanel::failed, this, &MainWindow::reportError);
  connect(qualityPanel_, &QualityPanel::selectionChanged, action("actionRefine"),
          [this](int count) { action("actionRefine")->setEnabled(count > 0); });
  connect(action("actionRefine"), &QAction::triggered, qualityPanel_,
          &QualityPanel::refineSelection);
  connect(editor_, &BoundaryEditor::trianglesBoxSelected, qualityPanel_,
          &QualityPanel::selectTrianglesInBox);
  connect(editor_, &BoundaryEditor::triangleClicked, qualityPanel_,
          &QualityPanel::selectTriangleAt);
  docks_.quality = makeDock("qualityDock", tr("Quality"), qualityPanel_, Qt::RightDockWidgetArea);

  improvePanel_ = new ImprovePanel(*document_);
  connect(improvePanel_, &ImprovePanel::status, this,
          [this](const QString& text) { messageLabel_->setFullText(text); });
  docks_.improve = makeDock("improveDock", tr("Improve"), improvePanel_, Qt::RightDockWidgetArea);
  // Its runs are shown in the view, the mesh updated step by step.
  improveDisplay_ =
      new ImproveDisplay(improvePanel_->controller(), *document_, *view_, *meshLayer_, this);

  tabifyDockWidget(docks_.display, docks_.history);
  tabifyDockWidget(docks_.history, docks_.problems);
  // The Improve dock has its own before/after histogram, so it can share the Quality dock's room.
  tabifyDockWidget(docks_.quality, docks_.improve);
  docks_.display->raise();
  docks_.quality->raise();
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(action("actionNew"));
  file->addAction(action("actionOpen"));
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  recentMenu_->setObjectName("recentMenu");
  connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
  file->addSeparator();
  file->addAction(action("actionSave"));
  file->addAction(action("actionSaveAs"));
  file->addAction(action("actionExport"));
  file->addSeparator();
  file->addAction(action("actionQuit"));

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(action("actionUndo"));
  edit->addAction(action("actionRedo"));
  edit->addSeparator();
  edit->addAction(action("actionSelectAll"));
  edit->addAction(action("actionDelete"));
  edit->addAction(action("actionDeleteLoop"));
  edit->addSeparator();
  edit->addAction(action("actionRepair"));

  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  tools->addActions(toolGroup_->actions());
  tools->addSeparator();
  tools->addAction(action("actionSnap"));

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  viewMenu_->addAction(action("actionFit"));
  viewMenu_->addAction(action("actionZoomIn"));
  viewMenu_->addAction(action("actionZoomOut"));
  viewMenu_->addSeparator();
  viewMenu_->addAction(action("actionCompare"));
  viewMenu_->addSeparator();
  for (const char* name :
       {"actionShowMesh", "actionShowEdges", "actionShowMeshVertices", "actionShowColourBar",
        "actionShowPartitionCuts", "actionShowBoundary", "actionShowBoundaryVertices",
        "actionShowVertexNumbers", "actionShowTargetSizes", "actionShowMarkers", "actionShowGrid"})
    viewMenu_->addAction(action(name));
  viewMenu_->addSeparator();
  QMenu* panels = viewMenu_->addMenu(tr("&Panels"));
  for (QDockWidget* dock : findChildren<QDockWidget*>())
    panels->addAction(dock->toggleViewAction());

  QMenu* mesh = menuBar()->addMenu(tr("&Mesh"));
  mesh->addAction(action("actionMesh"));
  mesh->addAction(action("actionCancelMesh"));
  mesh->addAction(action("actionClearMesh"));
  mesh->addSeparator();
  mesh->addAction(action("actionRefine"));

  stepper_->fillMenu(menuBar()->addMenu(tr("&Step")));

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  auto* shortcuts = help->addAction(tr("&Keyboard Shortcuts"));
  shortcuts->setObjectName("actionShortcuts");
  shortcuts->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Slash));
  connect(shortcuts, &QAction::triggered, this, [this] {
    showShortcutsDialog(this);
    focusView();
  });
  auto* guide = help->addAction(tr("&User Guide"));
  guide->setObjectName("actionUserGuide");
  guide->setShortcut(QKeySequence::HelpContents);
  connect(guide, &QAction::triggered, this, [this] {
    showUserGuide(this);
    focusView();
  });
  help->addSeparator();
  auto* about = help->addAction(tr("&About FrontMesh"));
  connect(about, &QAction::triggered, this, [this] {
    QMessageBox::about(this, tr("About FrontMesh"),
                       tr("<h3>FrontMesh</h3><p>An interactive editor for 2D triangle meshes: draw "
                          "or open a boundary, mesh it with the advancing front and read its "
                          "quality.</p><p>Pan: middle or right drag, or Space+drag. Zoom: wheel "
                          "(about the cursor). Fit: F.</p>"));
    focusView();
  });
}

void MainWindow::createToolBars() {
  QToolBar* main = addToolBar(tr("Main"));
  main->setObjectName("mainToolBar");
  main->setIconSize(QSize(22, 22));
  for (const char* name : {"actionNew", "actionOpen", "actionSave", "actionExport"})
    main->addAction(action(name));
  main->addSeparator();
  main->addAction(action("actionUndo"));
  main->addAction(action("actionRedo"));
  main->addSeparator();
  main->addAction(action("actionFit"));
  main->addAction(action("actionZoomIn"));
  main->addAction(action("actionZoomOut"));
  main->addSeparator();
  main->addAction(action("actionMesh"));
  main->addAction(action("actionCancelMesh"));

  QToolBar* tools = new QToolBar(tr("Tools"), this);
  tools->setObjectName("toolsToolBar");
  tools->setIconSize(QSize(24, 24));
  addToolBar(Qt::LeftToolBarArea, tools);
  tools->addActions(toolGroup_->actions());
  tools->addSeparator();
  tools->addAction(action("actionDelete"));
  tools->addAction(action("actionDeleteLoop"));
  tools->addSeparator();
  tools->addAction(action("actionSnap"));

  addToolBar(stepper_->toolBar());
}

void MainWindow::createStatusBar() {
  messageLabel_ = new ElidedLabel;
  messageLabel_->setObjectName("messageLabel");
  messageLabel_->setTextFormat(Qt::PlainText);
  problemLabel_ = new ElidedLabel;
  problemLabel_->setObjectName("problemLabel");
  problemLabel_->setMaximumWidth(460);
  domainLabel_ = new QLabel;
  meshLabel_ = new QLabel;
  hoverLabel_ = new QLabel;
  hoverLabel_->setObjectName("hoverLabel");
  cursorLabel_ = new QLabel;
  cursorLabel_->setMinimumWidth(190);
  statusBar()->addWidget(messageLabel_, 1);
  statusBar()->addPermanentWidget(problemLabel_);
  statusBar()->addPermanentWidget(domainLabel_);
  statusBar()->addPermanentWidget(meshLabel_);
  statusBar()->addPermanentWidget(hoverLabel_);
  statusBar()->addPermanentWidget(cursorLabel_);
  connect(editor_, &BoundaryEditor::hint, messageLabel_, &ElidedLabel::setFullText);
  connect(view_, &VtkView::cursorMoved, this, [this](const Vec2& p) { showCursor(p.x(), p.y()); });
  connect(view_, &VtkView::cursorLeft, cursorLabel_, &QLabel::clear);
  connect(view_, &VtkView::cursorLeft, hoverLabel_, &QLabel::clear);
}

void MainWindow::connectDocument() {
  connect(document_, &Document::domainChanged, this, [this] {
    updateDomainStatus();
    scheduleValidation();
    // The repair's changes are of the domain it made; any other edit or an undo ends that.
    problemsPanel_->clearRepairChanges();
  });
  connect(document_, &Document::verticesMoved, this, &MainWindow::scheduleValidation);
  connect(document_, &Document::verticesMoved, problemsPanel_, &ProblemsPanel::clearRepairChanges);
  connect(document_, &Document::targetSizesChanged, this, &MainWindow::scheduleValidation);
  connect(document_, &Document::meshChanged, this, [this] {
    meshLayer_->setPartition(document_->partition());
    meshLayer_->setMesh(document_->mesh());
    partitionLayer_->setTree(document_->partition(), meshLayer_->bounds());
    action("actionShowPartitionCuts")->setEnabled(document_->partition() != nullptr);
    // The colour bar may have appeared: keep a fitted view clear of it.
    if (view_->isFitted()) view_->fitToData();
    updateMeshStatus();
    updateActions();
  });
  connect(document_, &Document::meshStaleChanged, this, [this](bool stale) {
    meshLayer_->setStale(stale);
    updateMeshStatus();
  });
  connect(document_, &Document::modifiedChanged, this, &MainWindow::updateTitle);
  connect(document_, &Document::filePathChanged, this, &MainWindow::updateTitle);
  connect(document_, &Document::optionsChanged, this, &MainWindow::saveLastOptions);
  connect(editor_, &BoundaryEditor::selectionChanged, this, [this] {
    boundaryLayer_->setSelection(editor_->selection());
    updateActions();
  });
  connect(document_->undoStack(), &QUndoStack::indexChanged, this, &MainWindow::updateActions);
}

void MainWindow::connectStepper() {
  // The view shows one stepping operation at a time: an improvement run ends the front's
  // session, and a front session applies the open improvement run (what it did is kept).
  connect(improvePanel_, &ImprovePanel::runStarting, stepper_, &Stepper::endSession);
  connect(stepper_, &Stepper::sessionStarting, improvePanel_, &ImprovePanel::apply);
  // Stepped runs are mesh runs too.
  connect(improvePanel_, &ImprovePanel::runStarting, autosave_, &Autosave::saveInBackground);
  connect(stepper_, &Stepper::sessionStarting, autosave_, &Autosave::saveInBackground);
  // Animate in the Mesher dock: a new session with the dock's options, playing at once.
  connect(mesherPanel_, &MesherPanel::animateRequested, this, [this] {
    stepper_->endSession();
    if (stepper_->startFromDocument()) {
      stepper_->controller().play();
      if (view_->isFitted()) view_->fitToData();
    }
  });
  // A partition is animated coloured by partition, with its cuts; the colouring the user had
  // comes back with the document's mesh.
  // Following the steps zooms in; a view that was fitted before the session is fitted after it.
  connect(stepper_, &Stepper::sessionStarting, this,
          [this] { fittedBeforeSession_ = view_->isFitted(); });
  connect(stepper_, &Stepper::sessionChanged, this, [this](bool active) {
    if (!active && fittedBeforeSession_) view_->fitToData();
    const bool partition = active && stepper_->source() == Stepper::Source::Partition;
    if (partition && !colouringBeforePartition_) {
      colouringBeforePartition_ = meshLayer_->colouring();
      setColouring(MeshLayer::Colouring::Partition);
    } else if (!partition && colouringBeforePartition_) {
      setColouring(*colouringBeforePartition_);
      colouringBeforePartition_.reset();
    }
    action("actionShowPartitionCuts")->setEnabled(partition || document_->partition() != nullptr);
    if (view_->isFitted()) view_->fitToData();
  });
}

// --- settings --------------------------------------------------------------------------------

void MainWindow::readSettings(bool restoreLayout) {
  if (!restoreLayout) return;
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  layoutRestored_ = restoreState(settings.value("window/state").toByteArray());
  settings.beginGroup("view");
  for (QAction* a : findChildren<QAction*>()) {
    if (!a->isCheckable() ||
        !(a->objectName().startsWith("actionShow") || a->objectName() == "actionSmoothLines"))
      continue;
    a->setChecked(settings.value(a->objectName(), a->isChecked()).toBool());
  }
  colouringBox_->setCurrentIndex(
      settings.value("colouring", colouringBox_->currentIndex()).toInt());
  settings.endGroup();
  settings.beginGroup("editor");
  boundaryPanel_->setGridSpacing(settings.value("gridSpacing", editor_->gridSpacing()).toDouble());
  action("actionSnap")->setChecked(settings.value("snap", false).toBool());
  settings.endGroup();
  settings.beginGroup("quality");
  if (auto m = parseMetric(settings.value("metric").toString().toStdString()))
    qualityPanel_->setMetric(*m);
  qualityPanel_->setBins(settings.value("bins", qualityPanel_->bins()).toInt());
  qualityPanel_->setRange(settings.value("fullRange", false).toBool() ? QualityPanel::Range::Full
                                                                      : QualityPanel::Range::Data);
  qualityPanel_->setWorstCount(settings.value("worst", qualityPanel_->worstCount()).toInt());
  if (auto scale = parseCountScale(settings.value("scale").toString()))
    qualityPanel_->setScale(*scale);
  settings.endGroup();
  improvePanel_->readSettings(settings);
  document_->reset({}, nullptr, readOptions(settings), QString());
}

void MainWindow::writeSettings() {
  if (!restoreSettings_) return;
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  settings.beginGroup("view");
  for (QAction* a : findChildren<QAction*>())
    if (a->isCheckable() &&
        (a->objectName().startsWith("actionShow") || a->objectName() == "actionSmoothLines"))
      settings.setValue(a->objectName(), a->isChecked());
  settings.setValue("colouring", colouringBox_->currentIndex());
  settings.endGroup();
  settings.beginGroup("editor");
  settings.setValue("gridSpacing", editor_->gridSpacing());
  settings.setValue("snap", editor_->snapToGrid());
  settings.endGroup();
  improvePanel_->writeSettings(settings);
  settings.beginGroup("quality");
  settings.setValue("metric", QString::fromUtf8(metricName(qualityPanel_->metric()).data()));
  settings.setValue("bins", qualityPanel_->bins());
  settings.setValue("fullRange", qualityPanel_->range() == QualityPanel::Range::Full);
  settings.setValue("worst", qualityPanel_->worstCount());
  settings.setValue("scale", countScaleName(qualityPanel_->scale()));
  settings.endGroup();
  saveLastOptions();
}

void MainWindow::saveLastOptions() {
  if (!restoreSettings_) return;
  QSettings settings;
  const MeshOptions& o = document_->options();
  settings.beginGroup("mesher");
  settings.setValue("algorithm", QString::fromUtf8(algorithmName(o.algorithm).data()));
  settings.setValue("automatic", o.size.automatic);
  settings.setValue("h", o.size.h);
  settings.setValue("cleanup", o.cleanup);
  settings.setValue("keepBoundary", o.keepBoundary);
  settings.setValue("threads", o.threads);
  settings.setValue("minAngle", o.delaunay.minAngle);
  settings.setValue("maxArea", o.delaunay.maxArea);
  settings.setValue("guarantee", o.minAngleGuarantee);
  settings.endGroup();
}

// --- files -----------------------------------------------------------------------------------

void MainWindow::focusView() {
  view_->setFocus(Qt::OtherFocusReason);
}

void MainWindow::reportError(const QString& title, const QString& message) {
  if (interactive_) {
    QMessageBox::critical(this, title, roundCoordinates(message, view_->worldPerPixel()));
    focusView();
  } else {
    std::fprintf(stderr, "frontmesh: %s\n", message.toLocal8Bit().constData());
  }
  messageLabel_->setFullText(roundCoordinates(message, view_->worldPerPixel()));
}

void MainWindow::reportDomainError(const QString& title, const QString& message) {
  reportError(title, message);
  if (validationTimer_.isActive()) validateNow();
  if (hasErrors(issues_)) problemMessage_ = messageLabel_->text();
}

Stepper::Hooks::Answer MainWindow::askKeep(const QString& title, const QString& question) {
  using Answer = Stepper::Hooks::Answer;
  // Without a user (the command line, tests) nothing waits for an answer.
  if (!interactive_) return Answer::Discard;
  QMessageBox box(QMessageBox::Question, title, question, QMessageBox::NoButton, this);
  QPushButton* keep = box.addButton(tr("Keep"), QMessageBox::AcceptRole);
  QPushButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
  box.addButton(QMessageBox::Cancel);
  box.setDefaultButton(keep);
  box.exec();
  focusView();
  if (box.clickedButton() == keep) return Answer::Keep;
  if (box.clickedButton() == discard) return Answer::Discard;
  return Answer::Cancel;
}

bool MainWindow::maybeSave() {
  if (!interactive_) return true;
  // An open improvement run is part of what would be lost.
  improvePanel_->apply();
  if (!document_->isModified()) return true;
  const auto answer = QMessageBox::warning(
      this, tr("Unsaved changes"),
      tr("\"%1\" has unsaved changes. Save them first?").arg(document_->displayName()),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  focusView();
  if (answer == QMessageBox::Save) return save();
  return answer == QMessageBox::Discard;
}

void MainWindow::newDocument() {
  if (!maybeSave()) return;
  mesherPanel_->cancelMeshing();
  document_->reset({}, nullptr, document_->options(), QString());
  view_->fitToData();
  messageLabel_->setFullText(tr("New domain: draw the outer boundary with the Outer tool (O)."));
}

void MainWindow::openDialog() {
  if (!maybeSave()) return;
  const QString dir =
      document_->filePath().isEmpty() ? QString() : QFileInfo(document_->filePath()).path();
  const QString path = QFileDialog::getOpenFileName(this, tr("Open"), dir, openFilter());
  focusView();
  if (!path.isEmpty()) openFile(path);
}

bool MainWindow::openFile(const QString& path) {
  ReadOptions read;
  if (QFileInfo(path).suffix().toLower() == "geojson") {
    if (geoProjection_)
      read.geojson = *geoProjection_;
    else if (interactive_ && !askGeoJsonProjection(this, QFileInfo(path).fileName(), read.geojson))
      return false;
  }
  QApplication::setOverrideCursor(Qt::WaitCursor);
  LoadResult result = loadFile(path, read);
  QApplication::restoreOverrideCursor();
  if (!result.file) {
    reportError(tr("Cannot open file"),
                tr("Cannot open %1:\n\n%2").arg(QFileInfo(path).fileName(), result.error));
    return false;
  }
  mesherPanel_->cancelMeshing();
  LoadedFile& file = *result.file;
  document_->reset(std::move(file.domain), std::move(file.mesh),
                   file.options ? *file.options : document_->options(),
                   QFileInfo(path).absoluteFilePath());
  editor_->clearSelection();
  view_->fitToData();
  addRecentFile(QFileInfo(path).absoluteFilePath());
  validateNow();
  messageLabel_->setFullText(tr("Opened %1").arg(QFileInfo(path).fileName()));
  return true;
}

bool MainWindow::recoverCrashedSession(bool ask) {
  const std::vector<Autosave::Orphan> orphans = Autosave::orphans(autosave_->directory());
  if (orphans.empty()) return false;
  const Autosave::Orphan& orphan = orphans.front();
  const QString name =
      orphan.originalPath.isEmpty() ? tr("Untitled") : QFileInfo(orphan.originalPath).fileName();
  const QString when = QLocale().toString(orphan.saved, QLocale::ShortFormat);
  if (ask) {
    QMessageBox box(QMessageBox::Question, tr("Recover unsaved changes"),
                    tr("FrontMesh did not close properly. Recover the unsaved changes to "
                       "\"%1\", autosaved at %2?")
                        .arg(name, when),
                    QMessageBox::NoButton, this);
    QPushButton* recover = box.addButton(tr("Recover"), QMessageBox::AcceptRole);
    QPushButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
    box.addButton(tr("Not Now"), QMessageBox::RejectRole);
    box.setDefaultButton(recover);
    box.exec();
    focusView();
    if (box.clickedButton() == discard) Autosave::discard(orphan);
    if (box.clickedButton() != recover) return false;
  }
  LoadResult result = loadFile(orphan.path);
  if (!result.file) {
    // The file stays, for another try or by hand.
    reportError(tr("Cannot recover"),
                tr("The autosaved document cannot be read:\n\n%1").arg(result.error));
    return false;
  }
  mesherPanel_->cancelMeshing();
  LoadedFile& file = *result.file;
  document_->reset(std::move(file.domain), std::move(file.mesh),
                   file.options ? *file.options : document_->options(), orphan.originalPath);
  document_->markUnsaved();
  editor_->clearSelection();
  view_->fitToData();
  validateNow();
  // This session keeps it from now on.
  autosave_->saveNow();
  Autosave::discard(orphan);
  messageLabel_->setFullText(
      tr("Recovered the changes to %1 autosaved at %2: save them to keep them.").arg(name, when));
  return true;
}

bool MainWindow::save() {
  // Only projects are saved in place; anything else opened is saved as a project.
  const QString path = document_->filePath();
  if (path.isEmpty() || QFileInfo(path).suffix().toLower() != "fmproj") return saveAsDialog();
  return saveTo(path);
}

bool MainWindow::saveAsDialog() {
  const QString current = document_->filePath();
  const QString suggestion =
      current.isEmpty()
          ? tr("untitled.fmproj")
          : QFileInfo(current).dir().filePath(QFileInfo(current).completeBaseName() + ".fmproj");
  QString path = QFileDialog::getSaveFileName(this, tr("Save Project"), suggestion,
                                              tr("FrontMesh projects (*.fmproj)"));
  focusView();
  if (path.isEmpty()) return false;
  if (QFileInfo(path).suffix().toLower() != "fmproj") path += ".fmproj";
  return saveTo(path);
}

bool MainWindow::saveTo(const QString& path) {
  // What the view shows is what is saved: an open improvement run first.
  improvePanel_->apply();
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const QString error = saveProject(*document_, path);
  QApplication::restoreOverrideCursor();
  if (!error.isEmpty()) {
    reportError(tr("Cannot save"), tr("The project was not saved:\n\n%1").arg(error));
    return false;
  }
  document_->markSaved(QFileInfo(path).absoluteFilePath());
  addRecentFile(QFileInfo(path).absoluteFilePath());
  messageLabel_->setFullText(tr("Saved %1").arg(QFileInfo(path).fileName()));
  return true;
}

void MainWindow::exportDialog() {
  const QString base = document_->filePath().isEmpty()
                           ? tr("mesh")
                           : QFileInfo(document_->filePath()).completeBaseName();
  QString selected;
  QString path =
      QFileDialog::getSaveFileName(this, tr("Export"), base + ".vtu", exportFilter(), &selected);
  focusView();
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) {
    // Take the extension from the chosen filter, e.g. "Gmsh mesh (*.msh)".
    const qsizetype star = selected.indexOf("*.");
    if (star >= 0) path += selected.mid(star + 1, selected.indexOf(')', star) - star - 1);
  }
  exportTo(path);
}

bool MainWindow::exportTo(const QString& path) {
  improvePanel_->apply();
  QString error;
  if (QFileInfo(path).suffix().toLower() == "png") {
    // While stepping, the image is the step's: the view with the legend and a caption.
    const QImage image = stepper_->controller().active() ? stepper_->stepImage() : viewImage();
    if (!image.save(path, "PNG")) error = tr("%1: cannot write the image").arg(path);
  } else {
    QApplication::setOverrideCursor(Qt::WaitCursor);
    error = exportFile(*document_, path);
    QApplication::restoreOverrideCursor();
  }
  if (!error.isEmpty()) {
    reportError(tr("Cannot export"), tr("Nothing was exported:\n\n%1").arg(error));
    return false;
  }
  messageLabel_->setFullText(tr("Exported %1").arg(QFileInfo(path).fileName()));
  return true;
}

void MainWindow::addRecentFile(const QString& path) {
  if (!restoreSettings_) return;
  QSettings settings;
  QStringList files = settings.value("recentFiles").toStringList();
  files.removeAll(path);
  files.prepend(path);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  settings.setValue("recentFiles", files);
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList files = QSettings().value("recentFiles").toStringList();
  int n = 0;
  for (const QString& path : files) {
    QAction* a = recentMenu_->addAction(
        QStringLiteral("&%1  %2").arg(++n % 10).arg(QFileInfo(path).fileName()));
    a->setToolTip(path);
    a->setStatusTip(path);
    connect(a, &QAction::triggered, this, [this, path] {
      if (maybeSave()) openFile(path);
    });
  }
  if (files.isEmpty()) recentMenu_->addAction(tr("No recent files"))->setEnabled(false);
  recentMenu_->addSeparator();
  QAction* clear = recentMenu_->addAction(tr("Clear List"));
  clear->setEnabled(!files.isEmpty());
  connect(clear, &QAction::triggered, this, [] { QSettings().remove("recentFiles"); });
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile() && isOpenable(url.toLocalFile())) {
      event->acceptProposedAction();
      return;
    }
}

void MainWindow::dropEvent(QDropEvent* event) {
  for (const QUrl& url : event->mimeData()->urls()) {
    if (!url.isLocalFile() || !isOpenable(url.toLocalFile())) continue;
    event->acceptProposedAction();
    // Open after the drop returns, so a dialog does not block the drag source.
    const QString path = url.toLocalFile();
    QTimer::singleShot(0, this, [this, path] {
      if (maybeSave()) openFile(path);
    });
    return;
  }
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  // Dock sizes apply once the window has its size. A layout restored from an earlier run (maybe
  // of a larger window) stays while it leaves the view its share; else this size's default.
  if (layoutApplied_) return;
  layoutApplied_ = true;
  if (layoutRestored_) {
    layout()->activate();
    if (view_->width() >= kLeastViewShare * width()) return;
    restoreState(defaultState_);
  }
  applyDefaultLayout();
}

int MainWindow::tabBarWidth(Qt::DockWidgetArea area) const {
  // The widest bar of tabbed docks in the area, at its tabs' full width (no title elided).
  int widest = 0;
  for (const QTabBar* bar : findChildren<QTabBar*>(Qt::FindDirectChildrenOnly)) {
    if (!bar->isVisible() || bar->count() == 0) continue;
    const QRect r = bar->geometry();
    const bool inArea = area == Qt::LeftDockWidgetArea ? r.right() <= view_->geometry().left()
                                                       : r.left() >= view_->geometry().right();
    if (inArea) widest = std::max(widest, bar->sizeHint().width());
  }
  return widest;
}

void MainWindow::applyDefaultLayout() {
  QDockWidget* boundary = docks_.boundary;
  QDockWidget* display = docks_.display;
  QDockWidget* mesher = docks_.mesher;
  QDockWidget* quality = docks_.quality;
  layout()->activate();
  // Wide enough for the panels' contents, so they do not scroll sideways, and for the tabs'
  // titles, so none is cut short in a window of the default size or larger (a smaller one keeps
  // its room for the view).
  const int scrollBar = style()->pixelMetric(QStyle::PM_ScrollBarExtent) + 4;
  const bool roomy = width() >= kDefaultWindowSize.width();
  const int left = std::max({300, boundaryPanel_->minimumSizeHint().width() + scrollBar,
                             roomy ? tabBarWidth(Qt::LeftDockWidgetArea) : 0});
  const int right = std::max({340, qualityPanel_->minimumSizeHint().width() + scrollBar,
                              roomy ? tabBarWidth(Qt::RightDockWidgetArea) : 0});
  resizeDocks({boundary, mesher}, {left, right}, Qt::Horizontal);
  resizeDocks({boundary, display}, {height() * 11 / 20, height() * 9 / 20}, Qt::Vertical);
  // The docks' widths as laid out (their tab bars and contents may want more than asked for).
  layout()->activate();
  if (view_->width() < kLeastViewShare * width()) {
    // Two columns of docks leave the view a strip of a small window: the left column's docks
    // join the right column's top tabs, and the one column leaves the view most of the width.
    for (QDockWidget* dock : {docks_.boundary, docks_.display, docks_.history, docks_.problems})
      tabifyDockWidget(mesher, dock);
    mesher->raise();
    const int column =
        std::min(right, static_cast<int>((1.0 - kLeastViewShare) * width() - scrollBar));
    resizeDocks({mesher}, {column}, Qt::Horizontal);
  }
  // Room for the dock's title and for the coarse-boundary advice that may appear under Mesh.
  const int mesherHeight = mesherPanel_->sizeHint().height() + 104;
  resizeDocks({mesher, quality}, {mesherHeight, std::max(300, height() - mesherHeight)},
              Qt::Vertical);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  mesherPanel_->cancelMeshing();
  writeSettings();
  event->accept();
}

// --- meshing and images ----------------------------------------------------------------------

bool MainWindow::meshNow() {
  autosave_->saveNow();
  MeshResult result = meshDomain(document_->domain(), document_->options());
  if (!result.ok()) {
    const MeshFailure failure = MeshFailure::describe(result, document_->domain().idBase);
    reportError(failure.title, failure.message);
    return false;
  }
  const QLocale locale;
  messageLabel_->setFullText(tr("Meshed: %1 triangles, %2 points")
                                 .arg(locale.toString(result.mesh.numTriangles()),
                                      locale.toString(result.mesh.numPoints())));
  auto partition = result.partition
                       ? std::make_shared<const PartitionTree>(std::move(*result.partition))
                       : nullptr;
  document_->undoStack()->push(new SetMeshCommand(
      *document_, tr("Mesh"), std::make_shared<const TriMesh>(std::move(result.mesh)),
      std::make_shared<const Domain>(document_->domain()), std::move(partition)));
  return true;
}

void MainWindow::setColouring(MeshLayer::Colouring colouring) {
  colouringBox_->setCurrentIndex(colouringBox_->findData(static_cast<int>(colouring)));
}

QImage MainWindow::viewImage() {
  view_->settle();
  return view_->grabFramebuffer();
}

QImage MainWindow::windowImage() {
  view_->settle();
  return grab().toImage();
}

// --- status ----------------------------------------------------------------------------------

void MainWindow::updateTitle() {
  setWindowTitle(tr("%1[*] \u2014 FrontMesh").arg(document_->displayName()));
  setWindowModified(document_->isModified());
}

void MainWindow::updateDomainStatus() {
  const Domain& d = document_->domain();
  const QLocale locale;
  QStringList parts{
      tr("%1 vertices").arg(locale.toString(static_cast<qlonglong>(d.vertices.size()))),
      tr("%1 segments").arg(locale.toString(static_cast<qlonglong>(d.segments.size())))};
  if (!d.holes.empty()) parts << tr("%n hole(s)", nullptr, static_cast<int>(d.holes.size()));
  domainLabel_->setText(parts.join(QStringLiteral(" \u00b7 ")));
}

void MainWindow::updateMeshStatus() {
  if (!document_->hasMesh()) {
    meshLabel_->setText(tr("No mesh"));
    meshLabel_->setToolTip(tr("Mesh the domain with Ctrl+M"));
    return;
  }
  const TriMesh& mesh = *document_->mesh();
  const QualitySummary rho = summarizeQuality(qualityValues(mesh, Metric::RadiusRatio),
                                              defaultThreshold(Metric::RadiusRatio));
  const QLocale locale;
  QString text = tr("%1 triangles \u00b7 %2 points \u00b7 \u03c1 min %3, mean %4")
                     .arg(locale.toString(mesh.numTriangles()), locale.toString(mesh.numPoints()),
                          QString::number(rho.min, 'f', 3), QString::number(rho.mean, 'f', 3));
  if (document_->meshIsStale()) text += tr(" \u00b7 out of date");
  meshLabel_->setText(text);
  meshLabel_->setToolTip(
      document_->meshIsStale()
          ? tr("The boundary changed since this mesh was made: mesh again (Ctrl+M)")
          : QString());
}

void MainWindow::updateActions() {
  const bool meshing = mesherPanel_ && mesherPanel_->isMeshing();
  const DomainSelection& s = editor_->selection();
  action("actionMesh")->setEnabled(!meshing);
  action("actionCancelMesh")->setEnabled(meshing);
  action("actionClearMesh")->setEnabled(document_->mesh() != nullptr && !meshing);
  action("actionDelete")->setEnabled(!s.empty());
  action("actionDeleteLoop")->setEnabled(!s.vertices.empty() || !s.segments.empty());
}

void MainWindow::showCursor(double x, double y) {
  const double wpp = view_->worldPerPixel();
  cursorLabel_->setText(tr("x %1   y %2").arg(formatCoordinate(x, wpp), formatCoordinate(y, wpp)));
  const Domain& d = document_->domain();
  const DomainPick pick = pickDomain(d, Vec2(x, y), BoundaryEditor::kPickPixels * wpp);
  hoverLabel_->setText(pickText(d, pick, wpp));
}

void MainWindow::scheduleValidation() {
  validationTimer_.start();
}

void MainWindow::validateNow() {
  validationTimer_.stop();
  issues_ =
      document_->domain().empty() ? std::vector<DomainIssue>{} : validate(document_->domain());
  boundaryLayer_->setIssues(issues_);
  problemsPanel_->setIssues(issues_, document_->domain().idBase, view_->worldPerPixel());
  action("actionRepair")->setEnabled(hasErrors(issues_));
  int errors = 0;
  const DomainIssue* first = nullptr;
  for (const DomainIssue& issue : issues_)
    if (issue.severity == DomainIssue::Severity::Error && errors++ == 0) first = &issue;
  if (first) {
    const QString message = roundCoordinates(
        QString::fromStdString(first->message(document_->domain().idBase)), view_->worldPerPixel());
    problemLabel_->setFullText(errors == 1
                                   ? tr("\u26a0 %1").arg(message)
                                   : tr("\u26a0 %1 (+%2 more)").arg(message).arg(errors - 1));
  } else {
    problemLabel_->setFullText(QString());
    // A message about errors that are gone now (an edit or an undo fixed them) goes with them.
    if (!problemMessage_.isEmpty() && messageLabel_->text() == problemMessage_)
      messageLabel_->setFullText(tr("The domain is valid."));
    problemMessage_.clear();
  }
}

void MainWindow::showIssue(const DomainIssue& issue) {
  const Domain& d = document_->domain();
  BBox box;
  DomainSelection selection;
  for (int s : issue.segments) {
    if (s < 0 || s >= static_cast<int>(d.segments.size())) continue;
    selection.segments.insert(s);
    const Segment& seg = d.segments[static_cast<size_t>(s)];
    if (seg.a >= 0 && seg.a < static_cast<int>(d.vertices.size())) box.extend(d.point(seg.a));
    if (seg.b >= 0 && seg.b < static_cast<int>(d.vertices.size())) box.extend(d.point(seg.b));
  }
  for (int v : issue.vertices)
    if (v >= 0 && v < static_cast<int>(d.vertices.size())) {
      selection.vertices.insert(v);
      box.extend(d.point(v));
    }
  if (issue.point.allFinite()) box.extend(issue.point);
  if (!box.empty()) {
    // The problem's box a third of the view each way, however small it is (a lone point gets a
    // small share of the domain around it). A problem already in view with more room than that
    // is only centred: the view never zooms out to show it.
    const Vec2 size = box.size();
    const double extent = std::max(size.x(), size.y());
    const double margin = extent > 0 ? extent : std::max(0.02 * d.bounds().diagonal(), 1e-12);
    const double before = view_->worldPerPixel();
    const BBox visible = view_->visibleBox();
    const bool inView = visible.contains(box.min) && visible.contains(box.max);
    view_->fitTo(box.inflated(margin));
    if (inView && before > 0 && view_->worldPerPixel() > before)
      view_->setView(box.center(), before);
  }
  editor_->setSelection(selection);
  messageLabel_->setFullText(roundCoordinates(
      QString::fromStdString(issue.message(document_->domain().idBase)), view_->worldPerPixel()));
  if (issue.severity == DomainIssue::Severity::Error) problemMessage_ = messageLabel_->text();
}

bool MainWindow::repair() {
  if (validationTimer_.isActive()) validateNow();
  const int idBase = document_->domain().idBase;
  RepairResult result = repairDomain(document_->domain(), problemsPanel_->repairTolerance());
  if (!result.changed()) {
    const bool open = std::any_of(issues_.begin(), issues_.end(), [](const DomainIssue& i) {
      return i.kind == DomainIssue::Kind::OpenLoop;
    });
    messageLabel_->setFullText(
        !hasErrors(issues_) ? tr("Nothing to repair: the domain is valid.")
        : open ? tr("Repair changed nothing: a loop is open; set the Problems dock's \"Close "
                    "gaps under\" above the gap's width to close it.")
               : tr("Repair changed nothing: the errors left need a hand (see Problems)."));
    return false;
  }
  const int changes = static_cast<int>(result.changes.size());
  const QString made = changes == 1 ? tr("1 change") : tr("%1 changes").arg(changes);
  editor_->clearSelection();
  document_->undoStack()->push(
      new EditDomainCommand(*document_, tr("Repair (%1)").arg(made), std::move(result.domain)));
  validateNow();
  problemsPanel_->setRepairChanges(result.changes, idBase, view_->worldPerPixel());
  docks_.problems->raise();
  const int left =
      static_cast<int>(std::count_if(result.remaining.begin(), result.remaining.end(),
                                     [](const DomainIssue& i) { return i.isError(); }));
  messageLabel_->setFullText(
      left == 0 ? tr("Repaired: %1; the domain is valid.").arg(made)
                : tr("Repaired: %1; %2 left (see Problems).")
                      .arg(made, left == 1 ? tr("1 error") : tr("%1 errors").arg(left)));
  return true;
}

void MainWindow::showRepairChange(const RepairChange& change) {
  const Domain& d = document_->domain();
  // The change's point with a small share of the domain around it: its ids are the domain's
  // before the repair, so nothing is selected.
  const double margin = std::max(0.02 * d.bounds().diagonal(), 1e-12);
  BBox box;
  box.extend(change.point);
  view_->fitTo(box.inflated(margin));
  editor_->clearSelection();
  messageLabel_->setFullText(
      roundCoordinates(QString::fromStdString(change.message(d.idBase)), view_->worldPerPixel()));
}

void MainWindow::zoomToTriangle(int triangle) {
  const TriMesh* mesh = document_->mesh().get();
  if (!mesh || triangle < 0 || triangle >= mesh->numTriangles()) return;
  const Triangle& t = mesh->triangle(triangle);
  BBox box;
  for (int c : t) box.extend(mesh->point(c));
  // The triangle and a few rings of neighbours around it; a long sliver gets less room around
  // it, so the view zooms in on it rather than out past the whole mesh.
  const double margin = std::max(0.25 * box.diagonal(),
                                 std::min(1.5 * box.diagonal(), 0.05 * mesh->bounds().diagonal()));
  view_->fitTo(box.inflated(margin));
  meshLayer_->setHighlight({triangle});
  const double rho = radiusRatio(mesh->point(t[0]), mesh->point(t[1]), mesh->point(t[2]));
  const double angle = minAngleDegrees(mesh->point(t[0]), mesh->point(t[1]), mesh->point(t[2]));
  messageLabel_->setFullText(tr("Triangle %1: \u03c1 = %2, min angle %3\u00b0")
                                 .arg(triangle)
                                 .arg(rho, 0, 'f', 4)
                                 .arg(angle, 0, 'f', 2));
}

void MainWindow::resampleWholeBoundary(double spacing) {
  const Domain& d = document_->domain();
  if (d.segments.empty()) return;
  std::vector<int> segments(d.segments.size());
  std::iota(segments.begin(), segments.end(), 0);
  try {
    Domain after = withResampledChains(d, {}, segments, spacing, boundaryPanel_->cornerAngle());
    editor_->clearSelection();
    document_->undoStack()->push(new EditDomainCommand(
        *document_, tr("Resample boundary to %1").arg(spacing), std::move(after)));
  } catch (const std::invalid_argument& e) {
    reportError(tr("Cannot resample"), QString::fromStdString(e.what()));
    return;
  }
  messageLabel_->setFullText(tr("Resampled the boundary to spacing %1.").arg(spacing));
}

void MainWindow::resampleSelection(double spacing, double cornerAngle) {
  const QString error = editor_->resampleSelection(spacing, cornerAngle);
  if (!error.isEmpty())
    reportError(tr("Cannot resample"), error);
  else
    messageLabel_->setFullText(tr("Resampled to spacing %1.").arg(spacing));
}

}  // namespace fm::ui
