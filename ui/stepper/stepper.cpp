#include "ui/stepper/stepper.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLocale>
#include <QMainWindow>
#include <QMenu>
#include <QPainter>
#include <QTimer>
#include <QToolBar>
#include <limits>

#include "core/domain/domain_topology.h"
#include "core/domain/validate.h"
#include "core/front/advancing_front.h"
#include "core/front/front_state.h"
#include "core/front/front_view.h"
#include "core/io/file_io.h"
#include "core/io/step_trace.h"
#include "core/io/trace_replay.h"
#include "core/io/triangle_format.h"
#include "core/partition/partition_tree.h"
#include "core/pipeline/make_mesher.h"
#include "ui/document/document.h"
#include "ui/document/document_commands.h"
#include "ui/document/mesh_failure.h"
#include "ui/layers/mesh_layer.h"
#include "ui/layers/partition_layer.h"
#include "ui/panels/panel_dock.h"
#include "ui/stepper/debugger_panel.h"
#include "ui/stepper/delaunay_explanation.h"
#include "ui/stepper/hybrid_explanation.h"
#include "ui/stepper/insertion_overlay_layer.h"
#include "ui/stepper/inspector_panel.h"
#include "ui/stepper/partition_explanation.h"
#include "ui/stepper/step_controller.h"
#include "ui/stepper/step_explanation.h"
#include "ui/stepper/step_legend.h"
#include "ui/stepper/step_overlay_layer.h"
#include "ui/stepper/step_panel.h"
#include "ui/stepper/teaching_panel.h"
#include "ui/style/actions.h"
#include "ui/view/vtk_view.h"

namespace fm::ui {

namespace {

constexpr int kLegendMargin = 10;
// A partition run has a few hundred events at most, each costing a node's assembly to replay:
// a snapshot at every one of them (thinned as the run grows) makes scrubbing instant.
constexpr TimelineOptions kPartitionTimeline{1, 40};

// A caption box along the bottom of an exported step image.
void paintCaption(QPainter& painter, const QSize& size, const QString& text) {
  if (text.isEmpty()) return;
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing);
  QFont font = painter.font();
  font.setPointSizeF(font.pointSizeF() * 1.1);
  painter.setFont(font);
  const QFontMetrics metrics(font);
  // Wrapped to the image's width, on as many lines as it takes.
  const int maxWidth = size.width() - 2 * kLegendMargin - 20;
  const QRect textBox =
      metrics.boundingRect(QRect(0, 0, maxWidth, size.height()), Qt::TextWordWrap, text);
  const QRect box(kLegendMargin, size.height() - kLegendMargin - textBox.height() - 10,
                  textBox.width() + 20, textBox.height() + 10);
  painter.setPen(QColor(0xc8, 0xd0, 0xd8));
  painter.setBrush(QColor(255, 255, 255, 230));
  painter.drawRoundedRect(box, 5, 5);
  painter.setPen(QColor(0x26, 0x32, 0x3f));
  painter.drawText(box.adjusted(10, 5, -10, -5), Qt::TextWordWrap | Qt::AlignLeft, text);
  painter.restore();
}

}  // namespace

Stepper::Stepper(QMainWindow& window, Document& document, VtkView& view, MeshLayer& meshLayer,
                 PartitionLayer& partitionLayer, Hooks hooks)
    : QObject(&window),
      window_(window),
      document_(document),
      view_(view),
      meshLayer_(meshLayer),
      partitionLayer_(partitionLayer),
      hooks_(std::move(hooks)),
      controller_(new StepController(this)),
      overlay_(new StepOverlayLayer(this)),
      insertionOverlay_(new InsertionOverlayLayer(this)),
      legend_(new StepLegendWidget(&view)) {
  view_.addLayer(overlay_);
  view_.addLayer(insertionOverlay_);
  view_.installEventFilter(this);
  legend_->move(kLegendMargin, kLegendMargin);
  legend_->hide();
  createActions();
  createDocks();

  dockTimer_.setSingleShot(true);
  connect(&dockTimer_, &QTimer::timeout, this, &Stepper::refresh);
  controller_->setCheck([this](const StepEvent& event) { return check(event); });
  connect(controller_, &StepController::stepped, this, &Stepper::refresh);
  connect(controller_, &StepController::runningChanged, this, [this](bool running) {
    // The docks skipped while playing catch up with the step shown.
    if (!running) refresh();
    updateActions();
  });
  connect(controller_, &StepController::halted, this, [this](qint64 step) {
    if (hooks_.showStatus && !problems_.empty())
      hooks_.showStatus(tr("Halted after step %1: %2")
                            .arg(step)
                            .arg(QString::fromStdString(problems_.back().message)));
  });
  connect(controller_, &StepController::finished, this, [this] {
    if (!hooks_.showStatus) return;
    const QString steps = QLocale().toString(static_cast<qlonglong>(controller_->position()));
    const QString triangles = QLocale().toString(controller_->operation().mesh().numTriangles());
    const QString keep = tr("Keep the mesh with Step \u203a Keep Stepped Mesh.");
    if (source_ == Source::Partition)
      hooks_.showStatus(tr("Divide and conquer is done after %1 events: %2 triangles. %3")
                            .arg(steps, triangles, keep));
    else if (source_ == Source::Delaunay)
      hooks_.showStatus(tr("The Delaunay mesher is done after %1 steps: %2 triangles. %3")
                            .arg(steps, triangles, keep));
    else if (source_ == Source::Hybrid)
      hooks_.showStatus(
          tr("The hybrid is done after %1 steps: %2 triangles. %3").arg(steps, triangles, keep));
    else
      hooks_.showStatus(tr("The front is closed after %1 steps: %2").arg(steps, keep));
  });
  connect(teaching_, &TeachingPanel::phaseChanged, this, [this] { refresh(); });
  connect(inspector_, &InspectorPanel::candidateSelected, this, [this] { refresh(); });
  connect(debugger_, &DebuggerPanel::problemActivated, this, &Stepper::showProblem);
  connect(inspector_, &InspectorPanel::stepRequested, controller_, &StepController::seek);

  auto documentChanged = [this] {
    if (source_ == Source::Document && !closing_) {
      endSession();
      if (hooks_.showStatus) hooks_.showStatus(tr("The domain changed: stepping ended."));
    }
  };
  connect(&document_, &Document::domainChanged, this, documentChanged);
  connect(&document_, &Document::verticesMoved, this, documentChanged);
  connect(&document_, &Document::targetSizesChanged, this, documentChanged);
  connect(&document_, &Document::optionsChanged, this, documentChanged);
  connect(&document_, &Document::meshChanged, this, [this] {
    if (controller_->active() && !closing_) endSession();
  });
  connect(&document_, &Document::optionsChanged, this, [this] {
    if (!controller_->active()) showIdleTeaching();
  });
  showIdleTeaching();
  updateActions();
}

void Stepper::showIdleTeaching() {
  const Algorithm algorithm = document_.options().algorithm;
  if (algorithm == Algorithm::DivideAndConquer)
    teaching_->showPartitionEvent(
        nullptr, tr("Step (or Animate in the Mesher dock) plays divide and conquer one event at "
                    "a time: the cuts in order, each leaf filling in, the merge zones last. The "
                    "lines of each event light up here."));
  else if (algorithm == Algorithm::Hybrid)
    teaching_->showHybridStep(
        QString(),
        tr("Step (or Animate in the Mesher dock) plays the front-Delaunay hybrid one step at a "
           "time: the boundary's triangulation, then round after round each centroid, each "
           "Laplace sweep and each flip. The lines of each phase light up here."));
  else if (algorithm == Algorithm::ConstrainedDelaunay || algorithm == Algorithm::Ruppert)
    teaching_->showDelaunayStep(
        std::monostate{}, false,
        tr("Step (or Animate in the Mesher dock) plays the Delaunay mesher one step at a time: "
           "each input vertex, each segment, the carving, then each refinement point with why it "
           "went in. The lines of each step light up here."));
  else
    teaching_->showStep(nullptr, nullptr);
}

Stepper::~Stepper() = default;

bool Stepper::eventFilter(QObject* watched, QEvent* event) {
  // Docks raised or the window resized: the step may have left the view's free part. After the
  // layout has settled.
  if (watched == &view_ && event->type() == QEvent::Resize && controller_->active())
    QTimer::singleShot(0, this, [this] {
      if (controller_->active()) followStep(true);
    });
  return QObject::eventFilter(watched, event);
}

void Stepper::createActions() {
  auto add = [this](QAction* a) {
    window_.addAction(a);
    return a;
  };
  auto* step = actions_.step =
      add(makeAction(this, "actionStep", tr("Step"), nullptr, QKeySequence(Qt::Key_Right),
                     tr("Make one triangle")));
  connect(step, &QAction::triggered, this, [this] {
    if (ensureSession()) controller_->step();
  });
  auto* many = actions_.stepMany = add(makeAction(this, "actionStepMany", tr("Step \u00d7N"),
                                                  nullptr, QKeySequence(Qt::SHIFT | Qt::Key_Right),
                                                  tr("Make N triangles (N in the Step controls)")));
  connect(many, &QAction::triggered, this, [this] {
    if (ensureSession()) controller_->stepMany(panel_->stepCount());
  });
  auto* play = actions_.play =
      add(makeAction(this, "actionPlay", tr("Play"), nullptr, QKeySequence(Qt::Key_P),
                     tr("Play or pause at the chosen speed")));
  play->setCheckable(true);
  connect(play, &QAction::triggered, this, [this](bool on) {
    if (on && ensureSession())
      controller_->play();
    else
      controller_->pause();
    updateActions();
  });
  auto* back = actions_.back =
      add(makeAction(this, "actionStepBack", tr("Back"), nullptr, QKeySequence(Qt::Key_Left),
                     tr("Undo the last step (replayed from a kept snapshot)")));
  connect(back, &QAction::triggered, controller_, &StepController::back);
  auto* reset = actions_.reset =
      add(makeAction(this, "actionStepReset", tr("Reset"), nullptr, QKeySequence(Qt::Key_Home),
                     tr("Back to the starting front")));
  connect(reset, &QAction::triggered, controller_, &StepController::reset);
  auto* end = actions_.runToEnd =
      add(makeAction(this, "actionRunToEnd", tr("Run to End"), nullptr, QKeySequence(Qt::Key_End),
                     tr("Step until the front is closed (or a problem halts it)")));
  connect(end, &QAction::triggered, this, [this] {
    if (ensureSession()) controller_->runToEnd();
  });

  auto* exportStep = actions_.exportStepImage =
      add(makeAction(this, "actionExportStepImage", tr("Export Step Image\u2026"), nullptr, {},
                     tr("Save the view with the legend and the step's caption")));
  connect(exportStep, &QAction::triggered, this, &Stepper::exportStepDialog);
  auto* frames = actions_.exportFrames =
      add(makeAction(this, "actionExportFrames", tr("Export Frame Sequence\u2026"), nullptr, {},
                     tr("Save a PNG every k steps of the run, for slides and videos")));
  connect(frames, &QAction::triggered, this, &Stepper::exportFramesDialog);
  auto* trace = actions_.loadTrace =
      add(makeAction(this, "actionLoadTrace", tr("Load Trace\u2026"), nullptr, {},
                     tr("Replay a trace written by frontmesh-cli mesh --trace")));
  connect(trace, &QAction::triggered, this, &Stepper::loadTraceDialog);
  auto* saveFront = actions_.saveFront =
      add(makeAction(this, "actionSaveFront", tr("Save Front\u2026"), nullptr, {},
                     tr("Save the current front as a domain (.poly)")));
  connect(saveFront, &QAction::triggered, this, &Stepper::saveFrontDialog);
  auto* loadFront = actions_.loadFront =
      add(makeAction(this, "actionLoadFront", tr("Load Front\u2026"), nullptr, {},
                     tr("Step the advancing front from a saved front (.poly), "
                        "even a broken one")));
  connect(loadFront, &QAction::triggered, this, &Stepper::loadFrontDialog);
  auto* keep = actions_.keepMesh =
      add(makeAction(this, "actionKeepSteppedMesh", tr("Keep Stepped Mesh"), nullptr, {},
                     tr("Make the mesh stepped so far the document's mesh (undoable)")));
  connect(keep, &QAction::triggered, this, &Stepper::keepMesh);
  auto* stop = actions_.endStepping =
      add(makeAction(this, "actionEndStepping", tr("End Stepping"), nullptr, {},
                     tr("Leave the stepping session and show the document's mesh")));
  connect(stop, &QAction::triggered, this, &Stepper::endSessionAsked);
  auto* legend = actions_.showLegend =
      add(makeAction(this, "actionShowStepLegend", tr("Step &Legend"), nullptr, {},
                     tr("Show what the step overlay's colours mean")));
  legend->setCheckable(true);
  legend->setChecked(true);
  connect(legend, &QAction::toggled, this, [this] { updateActions(); });
  auto* follow = actions_.followStep =
      add(makeAction(this, "actionFollowStep", tr("&Follow the Step"), nullptr, {},
                     tr("Pan and zoom to each step's neighbourhood (not while play "
                        "takes several steps a frame)")));
  follow->setCheckable(true);
  follow->setChecked(true);
  connect(follow, &QAction::toggled, this, [this](bool on) {
    if (on && controller_->active()) followStep();
  });
  auto* labels = actions_.showLabels =
      add(makeAction(this, "actionShowStepLabels", tr("Step L&abels"), nullptr, {},
                     tr("Number the candidates and name A, B and Opt in the view")));
  labels->setCheckable(true);
  labels->setChecked(true);
  connect(labels, &QAction::toggled, overlay_, &StepOverlayLayer::setLabelsVisible);

  toolBar_ = new QToolBar(tr("Step"), &window_);
  toolBar_->setObjectName("stepToolBar");
  toolBar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  for (QAction* a : {reset, back, step, many, play, end}) toolBar_->addAction(a);
}

void Stepper::fillMenu(QMenu* menu) {
  const Actions& a = actions_;
  menu->addActions({a.step, a.stepMany, a.play, a.back, a.reset, a.runToEnd});
  menu->addSeparator();
  menu->addActions({a.loadTrace, a.saveFront, a.loadFront});
  menu->addSeparator();
  menu->addActions({a.exportStepImage, a.exportFrames});
  menu->addSeparator();
  menu->addActions({a.showLegend, a.showLabels, a.followStep});
  menu->addSeparator();
  menu->addActions({a.keepMesh, a.endStepping});
}

void Stepper::createDocks() {
  const Actions& a = actions_;
  StepPanel::Options controls;
  controls.toggles = {a.followStep};
  controls.idleText = tr("No stepping session: press Step to start on the domain.");
  panel_ = new StepPanel(*controller_, {a.reset, a.back, a.step, a.stepMany, a.play, a.runToEnd},
                         controls);
  inspector_ = new InspectorPanel;
  teaching_ = new TeachingPanel;
  debugger_ = new DebuggerPanel({a.loadTrace, a.saveFront, a.loadFront});
  connect(debugger_, &DebuggerPanel::haltChanged, this, [this] { updateActions(); });

  auto makeDock = [&](const char* name, const QString& title, QWidget* content) {
    QDockWidget* dock = addPanelDock(window_, name, title, content, Qt::RightDockWidgetArea);
    docks_.push_back(dock);
    return dock;
  };
  makeDock("stepDock", tr("Step Controls"), panel_);
  makeDock("inspectorDock", tr("Inspector"), inspector_);
  makeDock("teachingDock", tr("Teaching"), teaching_);
  makeDock("debuggerDock", tr("Debugger"), debugger_);
}

void Stepper::tabifyDocks(QDockWidget* mesherDock, QDockWidget* qualityDock) {
  QDockWidget* steps = docks_[0];
  window_.tabifyDockWidget(mesherDock, steps);
  QDockWidget* previous = qualityDock;
  for (size_t i = 1; i < docks_.size(); ++i) {
    window_.tabifyDockWidget(previous, docks_[i]);
    previous = docks_[i];
  }
  qualityDock->raise();
  mesherDock->raise();
}

// --- sessions --------------------------------------------------------------------------------

bool Stepper::ensureSession() {
  return controller_->active() || startFromDocument();
}

bool Stepper::startFromDocument() {
  const Domain& domain = document_.domain();
  if (domain.empty()) {
    hooks_.reportError(tr("Nothing to step"),
                       tr("There is no domain: draw or open one, then step the front."));
    return false;
  }
  MeshPlan plan = planMesh(domain, document_.options());
  if (hasErrors(plan.issues)) {
    const QStringList lines = domainErrorLines(plan.issues, domain.idBase);
    hooks_.reportError(tr("Cannot step"),
                       tr("The domain is not valid (see the Problems dock):\n%1\n\nTo step a "
                          "broken front on purpose, use Step \u203a Load Front.")
                           .arg(lines.join('\n')));
    return false;
  }
  if (!plan.ok()) {
    QStringList lines;
    for (const OptionProblem& problem : plan.optionProblems)
      lines << QString::fromStdString(problem.message);
    hooks_.reportError(tr("Cannot step"),
                       tr("The meshing options are not valid:\n%1").arg(lines.join('\n')));
    return false;
  }
  const MeshSetup setup = std::move(*plan.setup);
  StepTimeline::Factory factory = [setup] { return makeMesher(setup); };
  if (setup.options.algorithm == Algorithm::DivideAndConquer) {
    startPartition(std::move(factory), setup.domain->bounds());
    return true;
  }
  const bool delaunay = setup.options.algorithm == Algorithm::ConstrainedDelaunay ||
                        setup.options.algorithm == Algorithm::Ruppert;
  delaunayMinAngle_ =
      setup.options.algorithm == Algorithm::Ruppert ? setup.options.delaunay.minAngle : 0.0;
  const Source source = delaunay                                       ? Source::Delaunay
                        : setup.options.algorithm == Algorithm::Hybrid ? Source::Hybrid
                                                                       : Source::Document;
  start(std::move(factory), source, document_.displayName());
  return true;
}

void Stepper::startPartition(StepTimeline::Factory factory, const BBox& bounds) {
  // Every run cuts the same tree: the first one's, shared by the mesh and cut layers.
  partitionTree_ = std::make_shared<const PartitionTree>(*viewOf<const PartitionTree>(*factory()));
  meshLayer_.setPartition(partitionTree_);
  meshLayer_.setCountingOutOfTree(true);
  partitionLayer_.setTree(partitionTree_, bounds);
  start(std::move(factory), Source::Partition, document_.displayName(), kPartitionTimeline);
}

bool Stepper::startFromTrace(const QString& path) {
  std::shared_ptr<const StepTrace> trace;
  try {
    trace = std::make_shared<const StepTrace>(readStepTrace(path.toStdString()));
  } catch (const std::exception& e) {
    hooks_.reportError(tr("Cannot load the trace"), QString::fromUtf8(e.what()));
    return false;
  }
  // The trace's starting front becomes the document's domain, so the boundary shows.
  Domain domain;
  for (const Vec2& p : trace->points) domain.addVertex(p);
  const int n = static_cast<int>(trace->points.size());
  for (const auto& [a, b] : trace->front)
    if (a >= 0 && b >= 0 && a < n && b < n) domain.addSegment(a, b, 1);
  closing_ = true;
  document_.reset(std::move(domain), nullptr, document_.options(), QString());
  closing_ = false;
  view_.fitToData();
  start([trace] { return std::make_unique<TraceReplay>(trace); }, Source::Trace,
        QFileInfo(path).fileName());
  if (hooks_.showStatus)
    hooks_.showStatus(
        tr("Replaying %1: %n step(s).", nullptr, static_cast<int>(trace->steps.size()))
            .arg(QFileInfo(path).fileName()));
  return true;
}

bool Stepper::startFromFrontState(const QString& path) {
  Domain domain;
  try {
    domain = readPoly(path.toStdString());
  } catch (const std::exception& e) {
    hooks_.reportError(tr("Cannot load the front"), QString::fromUtf8(e.what()));
    return false;
  }
  if (domain.segments.empty()) {
    hooks_.reportError(tr("Cannot load the front"),
                       tr("%1 has no segments: a front state is its front edges.").arg(path));
    return false;
  }
  auto frontStart = std::make_shared<const FrontStart>(frontStartFromDomain(domain));
  const int n = static_cast<int>(frontStart->points.size());
  for (const auto& seed : frontStart->edges)
    if (seed.edge.first < 0 || seed.edge.second < 0 || seed.edge.first >= n ||
        seed.edge.second >= n) {
      hooks_.reportError(tr("Cannot load the front"),
                         tr("%1: a segment names a vertex that does not exist.").arg(path));
      return false;
    }
  closing_ = true;
  document_.reset(std::move(domain), nullptr, document_.options(), QString());
  closing_ = false;
  view_.fitToData();
  const FrontOptions options = document_.options().front;
  auto size = std::make_shared<const UniformSizeField>(frontStart->size);
  start(
      [frontStart, size, options] {
        return std::make_unique<AdvancingFront>(frontStart->points, frontStart->edges,
                                                frontStart->freeVertices, frontStart->segments,
                                                size, options);
      },
      Source::FrontState, QFileInfo(path).fileName());
  return true;
}

void Stepper::start(StepTimeline::Factory factory, Source source, const QString& what,
                    const TimelineOptions& options) {
  emit sessionStarting();
  if (source != Source::Partition && partitionTree_) {
    // A front session after a partition one: the layers show the document's tree again.
    partitionTree_.reset();
    restorePartitionLayers();
  }
  problems_.clear();
  teachingStep_ = -1;
  checkedUpTo_ = 0;
  source_ = source;
  sourceName_ = what;
  seeking_ = true;  // the start is checked whole below
  controller_->start(std::move(factory), options);
  seeking_ = false;
  if (const Front* front = currentFront())
    problems_ = checkFront(controller_->operation().mesh().points, front->edges());
  // A partition's events are explained in the Teaching dock; the Inspector has front steps.
  // A partition's and a Delaunay run's steps are explained in the Teaching dock; the Inspector
  // has front steps.
  const char* explained =
      source == Source::Partition || source == Source::Delaunay || source == Source::Hybrid
          ? "teachingDock"
          : "inspectorDock";
  for (QDockWidget* dock : docks_)
    if (dock->objectName() == "stepDock" || dock->objectName() == explained) dock->raise();
  refresh();
  emit sessionChanged(true);
  if (hooks_.showStatus) {
    if (source == Source::Partition)
      hooks_.showStatus(
          tr("Animating the divide-and-conquer partition of %1 (%2 events): P plays, Right "
             "steps, Left goes back.")
              .arg(what)
              .arg(controller_->operation().plannedSteps()));
    else if (!problems_.empty())
      hooks_.showStatus(tr("Stepping %1: the starting front already has %n problem(s).", nullptr,
                           static_cast<int>(problems_.size()))
                            .arg(what));
    else
      hooks_.showStatus(tr("Stepping %1: Right steps, P plays, Left goes back.").arg(what));
  }
}

void Stepper::endSession() {
  if (!controller_->active()) return;
  controller_->stop();
  source_ = Source::None;
  problems_.clear();
  checkedUpTo_ = 0;
  overlay_->clearAll();
  insertionOverlay_->clear();
  inspector_->clear();
  showIdleTeaching();
  debugger_->showProblems({}, 0);
  if (partitionTree_) {
    partitionTree_.reset();
    restorePartitionLayers();
  } else {
    meshLayer_.setMesh(document_.mesh());
  }
  meshLayer_.setStale(document_.meshIsStale());
  refresh();
  emit sessionChanged(false);
}

bool Stepper::endSessionAsked() {
  if (!controller_->active()) return true;
  const int triangles = controller_->operation().mesh().numTriangles();
  if (triangles > 0 && hooks_.askKeep) {
    const QString question =
        controller_->done()
            ? tr("The stepped mesh is finished (%1 triangles). Keep it as the document's mesh?")
            : tr("The stepped mesh has %1 triangles so far. Keep it as the document's mesh?");
    switch (hooks_.askKeep(tr("End Stepping"), question.arg(QLocale().toString(triangles)))) {
      case Hooks::Answer::Keep:
        return keepMesh();
      case Hooks::Answer::Discard:
        break;
      case Hooks::Answer::Cancel:
        return false;
    }
  }
  endSession();
  if (hooks_.showStatus)
    hooks_.showStatus(triangles > 0 ? tr("Stepping ended; the stepped mesh was discarded.")
                                    : tr("Stepping ended."));
  return true;
}

void Stepper::restorePartitionLayers() {
  // The stepped mesh may be gone with its operation: let go of it before recolouring.
  meshLayer_.setMesh(nullptr);
  meshLayer_.setCountingOutOfTree(false);
  meshLayer_.setPartition(document_.partition());
  meshLayer_.setMesh(document_.mesh());
  partitionLayer_.setTree(document_.partition(), meshLayer_.bounds());
}

bool Stepper::keepMesh() {
  if (!controller_->active()) return false;
  auto mesh = std::make_shared<TriMesh>(controller_->operation().mesh());
  if (!mesh->hasAdjacency()) mesh->buildAdjacency();
  const qint64 steps = controller_->position();
  closing_ = true;
  // A partition run's mesh keeps its cut tree, so it stays coloured by partition.
  document_.undoStack()->push(
      new SetMeshCommand(document_, tr("Stepped mesh (%1 steps)").arg(steps), std::move(mesh),
                         std::make_shared<const Domain>(document_.domain()), partitionTree_));
  closing_ = false;
  endSession();
  if (hooks_.showStatus)
    hooks_.showStatus(tr("Kept the stepped mesh (%1 steps): undo takes it back.").arg(steps));
  return true;
}

bool Stepper::saveFrontState(const QString& path) {
  const Front* front = controller_->active() ? currentFront() : nullptr;
  if (!front) {
    hooks_.reportError(tr("Cannot save the front"), tr("There is no front: start stepping first."));
    return false;
  }
  const std::vector<int> freeVertices = viewOf<FrontView>(controller_->operation())->freeVertices();
  // Each vertex keeps the length of its shortest front edge as its target size, so the loaded
  // front is meshed at about the same size.
  const TriMesh& mesh = controller_->operation().mesh();
  Domain domain = frontStateDomain(mesh, *front, freeVertices);
  std::vector<double> shortest(domain.vertices.size(), 0.0);
  for (const Segment& s : domain.segments) {
    const double length = (domain.point(s.b) - domain.point(s.a)).norm();
    for (int v : {s.a, s.b}) {
      double& h = shortest[static_cast<size_t>(v)];
      h = h > 0 ? std::min(h, length) : length;
    }
  }
  for (size_t v = 0; v < domain.vertices.size(); ++v) domain.vertices[v].targetSize = shortest[v];
  try {
    writePoly(path.toStdString(), domain);
  } catch (const std::exception& e) {
    hooks_.reportError(tr("Cannot save the front"), QString::fromUtf8(e.what()));
    return false;
  }
  if (hooks_.showStatus)
    hooks_.showStatus(tr("Saved the front after step %1 (%2 edges) to %3")
                          .arg(controller_->position())
                          .arg(front->size())
                          .arg(QFileInfo(path).fileName()));
  return true;
}

void Stepper::setHaltOnProblem(bool on) {
  debugger_->setHaltOnProblem(on);
}

// --- checks and drawing ------------------------------------------------------------------------

const Front* Stepper::currentFront() const {
  if (!controller_->active()) return nullptr;
  const FrontView* view = viewOf<FrontView>(controller_->operation());
  return view ? &view->front() : nullptr;
}

DirectedEdge Stepper::queueHead() {
  FrontView* view = viewOf<FrontView>(controller_->operation());
  const int e = view ? view->nextBaseEdge() : -1;
  if (e < 0) return {-1, -1};
  return {view->front().edge(e).a, view->front().edge(e).b};
}

bool Stepper::check(const StepEvent& event) {
  const std::int64_t position = controller_->timeline().position();
  std::vector<FrontProblem> found;
  if (const auto* step = std::get_if<FrontStep>(&event)) {
    if (const Front* front = currentFront())
      found = checkStep(controller_->operation().mesh().points, *front, *step);
  } else if (const auto* error = std::get_if<OperationError>(&event)) {
    found.push_back(stalledProblem(*error, position - 1));
  }
  problems_.insert(problems_.end(), found.begin(), found.end());
  checkedUpTo_ = position;
  return found.empty() || !debugger_->haltOnProblem();
}

void Stepper::recheckAfterSeek() {
  const std::int64_t position = controller_->position();
  if (position < checkedUpTo_) {
    std::erase_if(problems_, [position](const FrontProblem& p) { return p.step >= position; });
    checkedUpTo_ = position;
  } else if (position > checkedUpTo_) {
    // Scrubbed past the checked steps: only the step landed on is checked.
    check(controller_->lastEvent());
  }
}

void Stepper::refresh() {
  const bool active = controller_->active();
  if (active) {
    if (!seeking_) recheckAfterSeek();
    const Operation& op = controller_->operation();
    if (source_ == Source::Delaunay || source_ == Source::Hybrid) {
      refreshDelaunay();
      updateActions();
      return;
    }
    meshLayer_.appendFrom(op.mesh());
    if (source_ == Source::Partition) {
      refreshPartition();
      updateActions();
      return;
    }
    const FrontStep* step = std::get_if<FrontStep>(&controller_->lastEvent());
    const std::int64_t position = controller_->position();
    // Each step is drawn over the cached mesh picture; the full one follows when stepping stops.
    view_.setMoving();
    // While playing or running to a step, the docks show about ten steps a second: more is a
    // blur, and each costs a relayout and repaint of the docks. A step skipped reaches them
    // within kDockRefreshMs (dockTimer_) even if no frame follows; a single step, a seek and
    // the end of a run show at once.
    const bool docksDue =
        !controller_->running() || !dockClock_.isValid() || dockClock_.elapsed() >= kDockRefreshMs;
    if (teachingStep_ != position && !docksDue && !dockTimer_.isActive())
      dockTimer_.start(
          static_cast<int>(std::max<qint64>(kDockRefreshMs - dockClock_.elapsed(), 1)));
    if (teachingStep_ != position && docksDue) {
      dockTimer_.stop();
      dockClock_.start();
      teachingStep_ = position;
      inspector_->showStep(
          step, &op.mesh(),
          static_cast<int>(std::min<std::int64_t>(position, std::numeric_limits<int>::max())));
      teaching_->showStep(step, &op.mesh());  // emits phaseChanged, which refreshes again
      return;
    }
    followStep();
    StepOverlayLayer::State state;
    state.mesh = &op.mesh();
    if (const Front* front = currentFront()) state.front = front->edges();
    state.queueHead = queueHead();
    state.step = step;
    state.phase = teaching_->phase();
    state.selectedCandidate = inspector_->selectedCandidate();
    for (const FrontProblem& p : problems_)
      if (p.step < 0 || p.step == position - 1) state.problems.push_back(p);
    overlay_->setState(state);
    legend_->setContent(overlay_->legendContent());
    debugger_->showProblems(problems_, position);
    if (const auto* error = std::get_if<OperationError>(&controller_->lastEvent());
        error && hooks_.showStatus)
      hooks_.showStatus(tr("The front failed: %1").arg(QString::fromStdString(error->message)));
  } else {
    teachingStep_ = -1;
    dockTimer_.stop();
  }
  updateActions();
}

void Stepper::refreshPartition() {
  const Operation& op = controller_->operation();
  const TriMesh& mesh = op.mesh();
  const auto* event = std::get_if<PartitionEvent>(&controller_->lastEvent());
  const std::int64_t position = controller_->position();
  if (teachingStep_ != position) {
    teachingStep_ = position;
    inspector_->showStep(nullptr, nullptr, 0);
    const QString caption = stepCaptionText();
    teaching_->showPartitionEvent(event, caption);
    if (hooks_.showStatus && position > 0) hooks_.showStatus(caption);
  }
  StepOverlayLayer::State state;
  state.mesh = &mesh;
  overlay_->setState(state);
  debugger_->showProblems(problems_, position);

  PartitionLayer::Progress progress;
  // The cuts come first in the event stream, one per inner node.
  int innerNodes = 0;
  for (const PartitionNode& node : partitionTree_->nodes) innerNodes += node.leaf() ? 0 : 1;
  progress.cuts = static_cast<int>(std::min<std::int64_t>(position, innerNodes));
  if (event && event->kind == PartitionEvent::Kind::Cut) {
    progress.currentCut = event->node;
  } else if (event && !controller_->done()) {  // the finished run is shown plain
    progress.focus = event->box;
    for (const auto& [a, b] : event->front)
      if (a >= 0 && b >= 0 && a < mesh.numPoints() && b < mesh.numPoints()) {
        progress.front.push_back(mesh.point(a));
        progress.front.push_back(mesh.point(b));
      }
  }
  partitionLayer_.setProgress(std::move(progress));
  if (const auto* error = std::get_if<OperationError>(&controller_->lastEvent());
      error && hooks_.showStatus)
    hooks_.showStatus(
        tr("Divide and conquer failed: %1").arg(QString::fromStdString(error->message)));
}

void Stepper::refreshDelaunay() {
  const TriMesh& mesh = controller_->operation().mesh();
  // Insertions replace triangles: the mesh layer is redrawn whole (Delaunay runs are stepped at
  // teaching sizes).
  meshLayer_.rebuildFrom(mesh);
  const StepEvent& event = controller_->lastEvent();
  insertionOverlay_->show(event, mesh);
  const std::int64_t position = controller_->position();
  if (teachingStep_ != position) {
    teachingStep_ = position;
    const QString caption = stepCaptionText();
    const auto* hybrid = dynamic_cast<const HybridMesher*>(&controller_->operation());
    if (source_ == Source::Hybrid && hybrid)
      teaching_->showHybridStep(position > 0 ? hybridPhaseTag(hybrid->lastStepPhase()) : QString(),
                                caption);
    else
      teaching_->showDelaunayStep(event, position > 0, caption);
    // The status line stays one line: the step and what it did, not the phase's lesson.
    if (hooks_.showStatus && position > 0)
      hooks_.showStatus(source_ == Source::Hybrid
                            ? tr("Step %1. %2").arg(position).arg(caption.section('\n', -1))
                            : caption);
  }
  if (const auto* error = std::get_if<OperationError>(&event); error && hooks_.showStatus)
    hooks_.showStatus((source_ == Source::Hybrid ? tr("The hybrid failed: %1")
                                                 : tr("The Delaunay mesher failed: %1"))
                          .arg(QString::fromStdString(error->message)));
}

QString Stepper::stepCaptionText() const {
  if (!controller_->active()) return {};
  const StepEvent& last = controller_->lastEvent();
  if (const auto* error = std::get_if<OperationError>(&last))
    return tr("Step %1: %2")
        .arg(controller_->position())
        .arg(QString::fromStdString(error->message));
  if (source_ == Source::Hybrid)
    if (const auto* hybrid = dynamic_cast<const HybridMesher*>(&controller_->operation()))
      return tr("Step %1. %2")
          .arg(controller_->position())
          .arg(explainHybridStep(last, *hybrid, controller_->position() > 0,
                                 document_.domain().idBase));
  if (source_ == Source::Delaunay)
    return tr("Step %1. %2")
        .arg(controller_->position())
        .arg(explainDelaunayStep(last, controller_->position() > 0, controller_->operation().mesh(),
                                 delaunayMinAngle_, document_.domain().idBase));
  if (source_ == Source::Partition) {
    const std::int64_t events = controller_->operation().plannedSteps();
    const auto* event = std::get_if<PartitionEvent>(&last);
    if (!event || !partitionTree_)
      return tr("Divide and conquer on %1: %2 leaves, %3 events")
          .arg(sourceName_)
          .arg(partitionTree_ ? partitionTree_->leafCount() : 0)
          .arg(events);
    return tr("Step %1 of %2. %3")
        .arg(controller_->position())
        .arg(events)
        .arg(explainPartitionEvent(*event, *partitionTree_));
  }
  if (const auto* step = std::get_if<FrontStep>(&last)) return stepCaption(*step);
  return tr("The starting front: %1").arg(sourceName_);
}

void Stepper::updateLegend() {
  // The front's legend; a partition is explained by the mesh layer's own.
  const bool show = controller_->active() && showsFront() && actions_.showLegend->isChecked();
  legend_->setVisible(show);
  if (show == !overlay_->legendRoom().isNull()) return;
  QMargins room;
  if (show) {
    // Fitted views keep the data beside the legend or below it, whichever leaves the domain
    // larger. The room is the full legend's and the side stays for the session, so following
    // the step does not jump as the legend lengthens and shortens with the steps.
    const QSize legendSize =
        stepLegendSize(legend_->font(), StepLegendContent::full()) + QSize(2, 2) * kLegendMargin;
    const QMargins left(legendSize.width(), 0, 0, 0);
    const QMargins top(0, legendSize.height(), 0, 0);
    const Vec2 size = view_.dataBounds().size();
    auto scale = [&](const QMargins& m) {
      return std::min((view_.width() - m.left()) / std::max(size.x(), 1e-300),
                      (view_.height() - m.top()) / std::max(size.y(), 1e-300));
    };
    room = scale(top) > scale(left) ? top : left;
  }
  overlay_->setLegendRoom(room);
  if (view_.isFitted()) view_.fitToData();
}

void Stepper::followStep(bool zoom) {
  if (!actions_.followStep->isChecked() || !showsFront()) return;
  // Play that batches steps into frames would pan the view every frame.
  if (controller_->running() && controller_->lastFrameSteps() > 1) return;
  const TriMesh& mesh = controller_->operation().mesh();
  auto valid = [&mesh](int v) { return v >= 0 && v < mesh.numPoints(); };
  BBox box;
  double length = 0.0;
  if (const auto* step = std::get_if<FrontStep>(&controller_->lastEvent());
      step && valid(step->base.first) && valid(step->base.second)) {
    const Vec2 a = mesh.point(step->base.first), b = mesh.point(step->base.second);
    length = (b - a).norm();
    box.extend(a);
    box.extend(b);
    box.extend(step->apex);
    box.extend(step->opt);
    for (const Candidate& c : step->candidates) box.extend(c.position);
    if (!step->radii.empty()) {
      const double r = *std::max_element(step->radii.begin(), step->radii.end());
      box.extend(step->opt - Vec2(r, r));
      box.extend(step->opt + Vec2(r, r));
    }
  } else if (const DirectedEdge head = queueHead(); valid(head.first) && valid(head.second)) {
    // Before the first step: where the next one starts.
    box.extend(mesh.point(head.first));
    box.extend(mesh.point(head.second));
    length = box.diagonal();
  }
  if (box.empty() || !(length > 0)) return;
  // The step and enough of the front around it to see where it sits: about eight base edges
  // across, more when its candidates reach further.
  const Vec2 centre = box.center();
  const double half = std::max(0.65 * std::max(box.size().x(), box.size().y()), 4.0 * length);
  BBox wanted;
  wanted.extend(centre - Vec2(half, half));
  wanted.extend(centre + Vec2(half, half));
  updateLegend();
  // The part of the view the legend and the colour bar leave free.
  const BBox free = view_.unobstructedBox();
  const Vec2 seen = free.size();
  const bool fits = free.contains(wanted.min) && free.contains(wanted.max);
  // Zoom when the whole domain is shown, when the step does not fit, or when it would be a
  // speck; otherwise keep the zoom and pan only when the step leaves the middle of the view,
  // so that most steps draw over the same cached picture.
  if (zoom || view_.isFitted() || !fits || 2 * half < std::min(seen.x(), seen.y()) / 3) {
    view_.fitTo(wanted);
    return;
  }
  const BBox middle = free.inflated(-0.2 * std::min(seen.x(), seen.y()));
  if (!middle.contains(box.min) || !middle.contains(box.max))
    view_.setView(view_.viewCenter() + (centre - free.center()), view_.worldPerPixel());
}

void Stepper::updateActions() {
  const bool active = controller_->active();
  const bool done = controller_->done();
  const bool atStart = controller_->position() == 0;
  const Actions& a = actions_;
  a.step->setEnabled(!done);
  a.stepMany->setEnabled(!done);
  a.play->setEnabled(!done || controller_->playing());
  a.runToEnd->setEnabled(!done);
  a.back->setEnabled(active && !atStart);
  a.reset->setEnabled(active && !atStart);
  a.saveFront->setEnabled(active && currentFront() != nullptr);
  a.showLabels->setEnabled(showsFront());
  a.exportStepImage->setEnabled(active);
  a.keepMesh->setEnabled(active && controller_->operation().mesh().numTriangles() > 0);
  a.endStepping->setEnabled(active);
  {
    const QSignalBlocker blocker(a.play);
    a.play->setChecked(controller_->playing());
    a.play->setText(controller_->playing() ? tr("Pause") : tr("Play"));
  }
  updateLegend();
}

void Stepper::showProblem(int index) {
  if (index < 0 || index >= static_cast<int>(problems_.size()) || !controller_->active()) return;
  const FrontProblem& p = problems_[static_cast<size_t>(index)];
  const TriMesh& mesh = controller_->operation().mesh();
  BBox box;
  box.extend(p.where);
  for (int v : p.vertices)
    if (v >= 0 && v < mesh.numPoints()) box.extend(mesh.point(v));
  const double pad = std::max(box.diagonal(), 0.02 * mesh.bounds().diagonal());
  view_.fitTo(box.inflated(pad));
  if (hooks_.showStatus) hooks_.showStatus(QString::fromStdString(p.message));
}

// --- images ------------------------------------------------------------------------------------

QImage Stepper::stepImage() {
  view_.settle();
  QImage image = view_.grabFramebuffer();
  if (image.isNull() || !controller_->active()) return image;
  QPainter painter(&image);
  const QSize logical = image.deviceIndependentSize().toSize();
  if (actions_.showLegend->isChecked() && showsFront())
    paintStepLegend(painter, QPoint(kLegendMargin, kLegendMargin), legend_->font(),
                    legend_->content());
  paintCaption(painter, logical, stepCaptionText());
  return image;
}

int Stepper::exportFrames(const QString& directory, int every, int maxFrames) {
  if (every < 1 || !ensureSession()) return -1;
  if (!QDir().mkpath(directory)) {
    hooks_.reportError(tr("Cannot export frames"), tr("Cannot create %1").arg(directory));
    return -1;
  }
  controller_->pause();
  int written = 0;
  for (std::int64_t k = 0; written < maxFrames; k += every) {
    controller_->seek(k);
    const QString path = QDir(directory).filePath(
        QStringLiteral("step_%1.png").arg(controller_->position(), 6, 10, QLatin1Char('0')));
    if (!stepImage().save(path, "PNG")) {
      hooks_.reportError(tr("Cannot export frames"), tr("Cannot write %1").arg(path));
      return -1;
    }
    ++written;
    if (controller_->done() || controller_->position() < k) break;
  }
  if (hooks_.showStatus) hooks_.showStatus(tr("Wrote %1 frames to %2").arg(written).arg(directory));
  return written;
}

// --- dialogs -----------------------------------------------------------------------------------

void Stepper::exportStepDialog() {
  const QString path = QFileDialog::getSaveFileName(
      &window_, tr("Export Step Image"), QStringLiteral("step_%1.png").arg(controller_->position()),
      tr("PNG images (*.png)"));
  if (path.isEmpty()) return;
  if (!stepImage().save(path, "PNG"))
    hooks_.reportError(tr("Cannot export"), tr("%1: cannot write the image").arg(path));
  else if (hooks_.showStatus)
    hooks_.showStatus(tr("Exported %1").arg(QFileInfo(path).fileName()));
}

void Stepper::exportFramesDialog() {
  const QString directory =
      QFileDialog::getExistingDirectory(&window_, tr("Export Frames Into"), QDir::homePath());
  if (directory.isEmpty()) return;
  bool ok = false;
  const int every = QInputDialog::getInt(
      &window_, tr("Export Frames"), tr("One frame every k steps, k ="), 10, 1, 1000000, 1, &ok);
  if (!ok) return;
  QApplication::setOverrideCursor(Qt::WaitCursor);
  exportFrames(directory, every);
  QApplication::restoreOverrideCursor();
}

void Stepper::loadTraceDialog() {
  if (hooks_.maySave && !hooks_.maySave()) return;
  const QString path = QFileDialog::getOpenFileName(
      &window_, tr("Load Trace"), QString(), tr("Step traces (*.jsonl *.json);;All files (*)"));
  if (!path.isEmpty()) startFromTrace(path);
}

void Stepper::saveFrontDialog() {
  const QString path = QFileDialog::getSaveFileName(
      &window_, tr("Save Front"), QStringLiteral("front_step_%1.poly").arg(controller_->position()),
      tr("Triangle .poly (*.poly)"));
  if (!path.isEmpty()) saveFrontState(path);
}

void Stepper::loadFrontDialog() {
  if (hooks_.maySave && !hooks_.maySave()) return;
  const QString path = QFileDialog::getOpenFileName(&window_, tr("Load Front"), QString(),
                                                    tr("Triangle .poly (*.poly)"));
  if (!path.isEmpty()) startFromFrontState(path);
}

}  // namespace fm::ui
