#include "ui/panels/mesher_panel.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "core/delaunay/delaunay_options.h"
#include "core/quality/triangle_quality.h"
#include "ui/document/document.h"
#include "ui/document/document_commands.h"
#include "ui/document/mesh_failure.h"
#include "ui/document/mesh_job.h"

namespace fm::ui {

namespace {

std::shared_ptr<const PartitionTree> partitionOf(MeshResult& result) {
  return result.partition ? std::make_shared<const PartitionTree>(std::move(*result.partition))
                          : nullptr;
}

QString algorithmTitle(Algorithm a) {
  switch (a) {
    case Algorithm::AdvancingFront:
      return MesherPanel::tr("Advancing front");
    case Algorithm::DivideAndConquer:
      return MesherPanel::tr("Divide and conquer");
    case Algorithm::ConstrainedDelaunay:
      return MesherPanel::tr("Constrained Delaunay");
    case Algorithm::Ruppert:
      return MesherPanel::tr("Ruppert refinement");
    case Algorithm::Hybrid:
      return MesherPanel::tr("Front-Delaunay hybrid");
  }
  return {};
}

// A sensible uniform size for a domain when the user first switches to one.
double suggestedSize(const Domain& domain) {
  const double diagonal = domain.bounds().diagonal();
  return diagonal > 0 ? diagonal / 40.0 : 0.05;
}

// Boundary segments longer than this many h make the mesh grade from them, not a uniform h.
constexpr double kCoarseBoundaryRatio = 2.0;

double longestSegment(const Domain& domain) {
  double longest = 0.0;
  const int n = static_cast<int>(domain.vertices.size());
  for (const Segment& s : domain.segments)
    if (s.a >= 0 && s.b >= 0 && s.a < n && s.b < n)
      longest = std::max(longest, (domain.point(s.a) - domain.point(s.b)).norm());
  return longest;
}

}  // namespace

MesherPanel::MesherPanel(Document& document, QWidget* parent)
    : QWidget(parent), document_(document), job_(new MeshJob(this)) {
  algorithm_ = new QComboBox;
  algorithm_->setObjectName("algorithmBox");
  for (Algorithm a : {Algorithm::AdvancingFront, Algorithm::DivideAndConquer,
                      Algorithm::ConstrainedDelaunay, Algorithm::Ruppert, Algorithm::Hybrid})
    algorithm_->addItem(algorithmTitle(a), QString::fromUtf8(algorithmName(a).data()));
  algorithm_->setToolTip(
      tr("The meshing algorithm: the advancing front, divide and conquer (the front in "
         "parallel parts), constrained Delaunay (the input's points only), Ruppert's Delaunay "
         "refinement (to an angle bound) or the front-Delaunay hybrid (centroids inserted into "
         "a Delaunay mesh of the boundary, smoothed and flipped, round after round)"));
  // The dock's width follows its other rows, not the longest algorithm's name.
  algorithm_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  algorithm_->setMinimumContentsLength(12);

  automaticSize_ = new QRadioButton(tr("Automatic"));
  automaticSize_->setToolTip(
      tr("Element sizes follow the boundary's own spacing and the per-vertex target sizes"));
  automaticSize_->setObjectName("automaticSizeButton");
  hybridSize_ = new QRadioButton(tr("Hybrid field"));
  hybridSize_->setObjectName("hybridSizeButton");
  hybridSize_->setToolTip(
      tr("Element sizes from the front-Delaunay hybrid's converged size field: a Laplace "
         "field of the boundary's spacing on the hybrid's own mesh of the domain (its options "
         "below)"));
  uniformSize_ = new QRadioButton(tr("Uniform h"));
  uniformSize_->setToolTip(tr("One target edge length everywhere"));
  auto* sizeGroup = new QButtonGroup(this);
  sizeGroup->addButton(automaticSize_);
  sizeGroup->addButton(hybridSize_);
  sizeGroup->addButton(uniformSize_);
  sizeH_ = new QDoubleSpinBox;
  sizeH_->setDecimals(5);
  sizeH_->setRange(1e-6, 1e6);
  sizeH_->setSingleStep(0.01);
  sizeH_->setToolTip(tr("Target edge length"));
  auto* sizeRow = new QHBoxLayout;
  sizeRow->addWidget(uniformSize_);
  sizeRow->addWidget(sizeH_, 1);

  cleanup_ = new QCheckBox(tr("Clean up (smoothing and flips)"));
  cleanup_->setToolTip(tr("A light smoothing-and-flips pass after meshing"));
  keepBoundary_ = new QCheckBox(tr("Keep boundary as given"));
  keepBoundary_->setObjectName("keepBoundaryBox");
  keepBoundary_->setToolTip(
      tr("Mesh on the boundary's segments exactly as they are. Unchecked, a segment longer "
         "than the local size is first split into equal pieces of about that size (the "
         "domain's own vertices stay, and the pieces keep the segment's marker)"));
  threads_ = new QSpinBox;
  threads_->setRange(0, 256);
  threads_->setSpecialValueText(tr("All cores"));
  threads_->setToolTip(tr("Threads for divide and conquer (0: all hardware threads)"));
  threadsLabel_ = new QLabel(tr("Threads"));
  leafSize_ = new QSpinBox;
  leafSize_->setObjectName("leafSizeBox");
  leafSize_->setRange(1, 100000000);
  leafSize_->setSingleStep(100);
  leafSize_->setSuffix(tr(" triangles"));
  leafSize_->setToolTip(
      tr("Divide and conquer: cut the domain until a part should hold at most this many "
         "triangles"));
  leafSizeLabel_ = new QLabel(tr("Leaf size"));
  minAngle_ = new QDoubleSpinBox;
  minAngle_->setObjectName("minAngleBox");
  minAngle_->setRange(0.0, kMaxRefinementAngle - 0.2);
  minAngle_->setDecimals(1);
  minAngle_->setSuffix(QStringLiteral("\u00b0"));
  minAngle_->setToolTip(
      tr("Ruppert: refine until no triangle has an angle below this (0: no angle bound); "
         "an input angle below it forces smaller ones next to it"));
  minAngleLabel_ = new QLabel(tr("Min angle"));
  guarantee_ = new QCheckBox(tr("Guarantee the min angle"));
  guarantee_->setObjectName("guaranteeBox");
  guarantee_->setToolTip(
      tr("After the front, refine the triangles below the min angle by Delaunay refinement "
         "until every triangle meets it (an input angle below it aside); the rest of the mesh "
         "stays as the front made it"));
  maxArea_ = new QDoubleSpinBox;
  maxArea_->setObjectName("maxAreaBox");
  maxArea_->setDecimals(6);
  maxArea_->setRange(0.0, 1e12);
  maxArea_->setSpecialValueText(tr("None"));
  maxArea_->setToolTip(tr("Ruppert: the largest triangle area wanted (None: no bound)"));
  maxAreaLabel_ = new QLabel(tr("Max area"));
  hybridAreaFactor_ = new QDoubleSpinBox;
  hybridAreaFactor_->setObjectName("hybridAreaFactorBox");
  hybridAreaFactor_->setRange(0.5, 100.0);
  hybridAreaFactor_->setDecimals(2);
  hybridAreaFactor_->setSingleStep(0.1);
  hybridAreaFactor_->setSuffix(QStringLiteral("\u00d7"));
  hybridAreaFactor_->setToolTip(
      tr("Hybrid: a triangle gets a centroid when its area exceeds this many times the "
         "equilateral triangle's of its corners' mean size (smaller: more triangles)"));
  hybridAreaFactorLabel_ = new QLabel(tr("Area factor"));
  hybridSweeps_ = new QSpinBox;
  hybridSweeps_->setObjectName("hybridSweepsBox");
  hybridSweeps_->setRange(1, 1000);
  hybridSweeps_->setToolTip(
      tr("Hybrid: Laplace sweeps of the node positions and sizes in each round"));
  hybridSweepsLabel_ = new QLabel(tr("Sweeps"));
  hybridRounds_ = new QSpinBox;
  hybridRounds_->setObjectName("hybridRoundsBox");
  hybridRounds_->setRange(1, 100000);
  hybridRounds_->setToolTip(
      tr("Hybrid: the most rounds (insert, smooth, reconnect) before the run stops unconverged"));
  hybridRoundsLabel_ = new QLabel(tr("Max rounds"));

  meshButton_ = new QPushButton(tr("Mesh"));
  meshButton_->setObjectName("primaryButton");
  meshButton_->setToolTip(tr("Mesh the domain (Ctrl+M)"));
  cancelButton_ = new QPushButton(QIcon(":/icons/cancel.svg"), tr("Cancel"));
  animateButton_ = new QPushButton(tr("Animate"));
  animateButton_->setObjectName("animateButton");
  cancelButton_->setToolTip(tr("Stop the running mesher (Esc in this panel)"));
  progress_ = new QProgressBar;
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  progress_->setFixedHeight(8);
  result_ = new QLabel;
  result_->setWordWrap(true);
  result_->setObjectName("resultLabel");
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  sizeAdvice_ = new QWidget;
  sizeAdvice_->setObjectName("sizeAdvice");
  sizeAdviceText_ = new QLabel;
  sizeAdviceText_->setWordWrap(true);
  auto* resample = new QPushButton(QIcon(":/icons/resample.svg"), tr("Resample to h"));
  resample->setObjectName("resampleToSizeButton");
  resample->setToolTip(tr("Resample every boundary loop and constraint to spacing h (undoable)"));
  connect(resample, &QPushButton::clicked, this,
          [this] { emit resampleBoundaryRequested(sizeH_->value()); });
  // The text above its button: a wrapped label beside a button is given one line's height and
  // is cut off in a narrow dock.
  auto* adviceLayout = new QVBoxLayout(sizeAdvice_);
  adviceLayout->setContentsMargins(0, 0, 0, 0);
  adviceLayout->addWidget(sizeAdviceText_);
  adviceLayout->addWidget(resample, 0, Qt::AlignLeft);

  auto* form = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form->addRow(tr("Algorithm"), algorithm_);
  sizeLabel_ = new QLabel(tr("Size"));
  // Automatic and the hybrid's field on one row: both are fields the mesher derives itself.
  auto* derivedSizes = new QHBoxLayout;
  derivedSizes->addWidget(automaticSize_);
  derivedSizes->addWidget(hybridSize_);
  derivedSizes->addStretch(1);
  form->addRow(sizeLabel_, derivedSizes);
  form->addRow(QString(), sizeRow);
  form->addRow(QString(), cleanup_);
  form->addRow(QString(), keepBoundary_);
  form->addRow(QString(), guarantee_);
  form->addRow(leafSizeLabel_, leafSize_);
  form->addRow(threadsLabel_, threads_);
  form->addRow(minAngleLabel_, minAngle_);
  form->addRow(maxAreaLabel_, maxArea_);
  form->addRow(hybridAreaFactorLabel_, hybridAreaFactor_);
  form->addRow(hybridSweepsLabel_, hybridSweeps_);
  form->addRow(hybridRoundsLabel_, hybridRounds_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(meshButton_, 1);
  buttons->addWidget(animateButton_);
  buttons->addWidget(cancelButton_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(progress_);
  layout->addWidget(result_);
  layout->addWidget(sizeAdvice_);
  layout->addStretch(1);

  connect(algorithm_, &QComboBox::currentIndexChanged, this, [this] { readOptions(); });
  connect(automaticSize_, &QRadioButton::toggled, this, [this] { readOptions(); });
  connect(sizeH_, &QDoubleSpinBox::valueChanged, this, [this] { readOptions(); });
  connect(cleanup_, &QCheckBox::toggled, this, [this] { readOptions(); });
  connect(keepBoundary_, &QCheckBox::toggled, this, [this] { readOptions(); });
  connect(threads_, &QSpinBox::valueChanged, this, [this] { readOptions(); });
  connect(leafSize_, &QSpinBox::valueChanged, this, [this] { readOptions(); });
  connect(minAngle_, &QDoubleSpinBox::valueChanged, this, [this] { readOptions(); });
  connect(guarantee_, &QCheckBox::toggled, this, [this] { readOptions(); });
  connect(maxArea_, &QDoubleSpinBox::valueChanged, this, [this] { readOptions(); });
  connect(hybridSize_, &QRadioButton::toggled, this, [this] { readOptions(); });
  connect(hybridAreaFactor_, &QDoubleSpinBox::valueChanged, this, [this] { readOptions(); });
  connect(hybridSweeps_, &QSpinBox::valueChanged, this, [this] { readOptions(); });
  connect(hybridRounds_, &QSpinBox::valueChanged, this, [this] { readOptions(); });
  connect(animateButton_, &QPushButton::clicked, this, [this] {
    readOptions();
    emit animateRequested();
  });
  connect(meshButton_, &QPushButton::clicked, this, &MesherPanel::startMeshing);
  connect(cancelButton_, &QPushButton::clicked, this, &MesherPanel::cancelMeshing);
  connect(&document_, &Document::optionsChanged, this,
          [this] { showOptions(document_.options()); });
  connect(&document_, &Document::domainChanged, this, &MesherPanel::updateSizeAdvice);
  connect(&document_, &Document::verticesMoved, this, &MesherPanel::updateSizeAdvice);
  auto domainEdited = [this] {
    if (!resultIsMesh_) showResult({});
  };
  connect(&document_, &Document::domainChanged, this, domainEdited);
  connect(&document_, &Document::verticesMoved, this, domainEdited);
  connect(&document_, &Document::targetSizesChanged, this, domainEdited);
  connect(&document_, &Document::meshChanged, this, &MesherPanel::refreshResult);
  connect(&document_, &Document::meshStaleChanged, this, &MesherPanel::refreshResult);
  connect(job_, &MeshJob::progressChanged, this,
          [this](double p) { progress_->setValue(static_cast<int>(std::lround(1000 * p))); });
  connect(job_, &MeshJob::finished, this, &MesherPanel::onFinished);

  showOptions(document_.options());
  updateEnabled();
  refreshResult();
}

bool MesherPanel::isMeshing() const {
  return job_->isRunning();
}

void MesherPanel::showOptions(const MeshOptions& options) {
  updating_ = true;
  const int index =
      algorithm_->findData(QString::fromUtf8(algorithmName(options.algorithm).data()));
  algorithm_->setCurrentIndex(std::max(0, index));
  automaticSize_->setChecked(options.size.automatic && !options.size.hybrid);
  hybridSize_->setChecked(options.size.automatic && options.size.hybrid);
  uniformSize_->setChecked(!options.size.automatic);
  sizeH_->setValue(options.size.h > 0 ? options.size.h : suggestedSize(document_.domain()));
  cleanup_->setChecked(options.cleanup);
  keepBoundary_->setChecked(options.keepBoundary);
  threads_->setValue(options.threads);
  leafSize_->setValue(
      static_cast<int>(std::clamp(std::lround(options.partition.leafTriangles), 1L, 100000000L)));
  minAngle_->setValue(options.delaunay.minAngle);
  guarantee_->setChecked(options.minAngleGuarantee);
  maxArea_->setValue(std::max(0.0, options.delaunay.maxArea));
  hybridAreaFactor_->setValue(options.hybrid.areaFactor);
  hybridSweeps_->setValue(options.hybrid.sweepsPerRound);
  hybridRounds_->setValue(options.hybrid.maxRounds);
  updating_ = false;
  updateEnabled();
}

void MesherPanel::readOptions() {
  if (updating_) return;
  MeshOptions options = document_.options();
  options.algorithm = parseAlgorithm(algorithm_->currentData().toString().toStdString())
                          .value_or(Algorithm::AdvancingFront);
  options.size.automatic = !uniformSize_->isChecked();
  options.size.hybrid = hybridSize_->isChecked();
  options.size.h = sizeH_->value();
  options.cleanup = cleanup_->isChecked();
  options.keepBoundary = keepBoundary_->isChecked();
  options.threads = threads_->value();
  // The box holds whole triangles; a fractional leaf size from a file is kept until edited.
  if (std::lround(options.partition.leafTriangles) != leafSize_->value())
    options.partition.leafTriangles = leafSize_->value();
  options.delaunay.minAngle = minAngle_->value();
  options.delaunay.maxArea = maxArea_->value();
  options.minAngleGuarantee = guarantee_->isChecked();
  // The boxes round to what they show; a file's finer value is kept until edited.
  if (std::abs(options.hybrid.areaFactor - hybridAreaFactor_->value()) > 0.005)
    options.hybrid.areaFactor = hybridAreaFactor_->value();
  options.hybrid.sweepsPerRound = hybridSweeps_->value();
  options.hybrid.maxRounds = hybridRounds_->value();
  document_.setOptions(options);
  updateEnabled();
}

void MesherPanel::updateEnabled() {
  const bool running = job_->isRunning();
  meshButton_->setEnabled(!running);
  cancelButton_->setEnabled(running);
  for (QWidget* w : std::initializer_list<QWidget*>{
           algorithm_, automaticSize_, hybridSize_, uniformSize_, cleanup_, keepBoundary_,
           guarantee_, threads_, leafSize_, minAngle_, maxArea_, hybridAreaFactor_, hybridSweeps_,
           hybridRounds_, animateButton_})
    w->setEnabled(!running);
  sizeH_->setEnabled(!running && uniformSize_->isChecked());
  const Algorithm algorithm = parseAlgorithm(algorithm_->currentData().toString().toStdString())
                                  .value_or(Algorithm::AdvancingFront);
  const bool dc = algorithm == Algorithm::DivideAndConquer;
  const bool ruppert = algorithm == Algorithm::Ruppert;
  // The Delaunay meshers take no size field and no cleanup: their points are the input's and
  // the refinement's own.
  const bool front = algorithm == Algorithm::AdvancingFront || dc;
  for (QWidget* w : std::initializer_list<QWidget*>{automaticSize_, hybridSize_, uniformSize_,
                                                    sizeH_, cleanup_, keepBoundary_, guarantee_})
    w->setVisible(front);
  const bool hybrid = algorithm == Algorithm::Hybrid || (front && hybridSize_->isChecked());
  for (QWidget* w :
       std::initializer_list<QWidget*>{hybridAreaFactor_, hybridAreaFactorLabel_, hybridSweeps_,
                                       hybridSweepsLabel_, hybridRounds_, hybridRoundsLabel_})
    w->setVisible(hybrid);
  sizeLabel_->setVisible(front);
  threads_->setVisible(dc);
  threadsLabel_->setVisible(dc);
  leafSize_->setVisible(dc);
  leafSizeLabel_->setVisible(dc);
  // The bounds are Ruppert's, and the front's when it guarantees them.
  const bool bounded = ruppert || (front && guarantee_->isChecked());
  for (QWidget* w :
       std::initializer_list<QWidget*>{minAngle_, minAngleLabel_, maxArea_, maxAreaLabel_})
    w->setVisible(bounded);
  animateButton_->setToolTip(
      dc      ? tr("Play the divide and conquer one event at a time: the cuts in order, each leaf "
                        "filling in its colour, the merge zones last (the Step controls)")
      : front ? tr("Play the advancing front one triangle at a time (the Step controls)")
      : algorithm == Algorithm::Hybrid
          ? tr("Play the hybrid one step at a time: the boundary's Delaunay triangulation, then "
               "round after round each centroid inserted, each Laplace sweep and each flip, with "
               "what the phase does (the Step controls)")
          : tr("Play the Delaunay mesher one point at a time: the input vertices, the "
               "segments, the carving and each refinement point, with why it went in (the "
               "Step controls)"));
  progress_->setVisible(running);
  updateSizeAdvice();
}

void MesherPanel::updateSizeAdvice() {
  const MeshOptions& o = document_.options();
  const double longest = longestSegment(document_.domain());
  // Only the front meshers take h, and only a boundary kept as given grades from its long
  // segments; else they are split to h.
  const bool front =
      o.algorithm == Algorithm::AdvancingFront || o.algorithm == Algorithm::DivideAndConquer;
  const bool coarse = front && o.keepBoundary && !o.size.automatic && o.size.h > 0 &&
                      longest > kCoarseBoundaryRatio * o.size.h && !job_->isRunning();
  if (coarse)
    sizeAdviceText_->setText(
        tr("Boundary segments are up to %1\u00d7 h long; the mesh grades from them.")
            .arg(longest / o.size.h, 0, 'f', 0));
  sizeAdvice_->setVisible(coarse);
}

void MesherPanel::showResult(const QString& text, const std::shared_ptr<const TriMesh>& mesh) {
  resultText_ = text;
  resultMesh_ = mesh;
  resultIsMesh_ = mesh != nullptr;
  refreshResult();
}

void MesherPanel::refreshResult() {
  if (job_->isRunning()) return;  // "Meshing…" until the run ends
  if (resultIsMesh_ && resultMesh_.lock() != document_.mesh()) {
    resultText_.clear();
    resultIsMesh_ = false;
  }
  result_->setText(resultIsMesh_ && document_.meshIsStale()
                       ? tr("%1 (out of date: the domain has changed)").arg(resultText_)
                       : resultText_);
  result_->setVisible(!result_->text().isEmpty());
}

void MesherPanel::startMeshing() {
  if (job_->isRunning()) return;
  if (document_.domain().empty()) {
    emit status(tr("Nothing to mesh: draw or open a boundary first."));
    return;
  }
  readOptions();
  emit meshStarting();
  job_->start(document_.domain(), document_.options());
  result_->setText(tr("Meshing\u2026"));
  result_->setVisible(true);
  updateEnabled();
  emit meshingChanged(true);
  emit status(tr("Meshing\u2026"));
}

void MesherPanel::cancelMeshing() {
  if (!job_->isRunning()) return;
  job_->cancel();
  emit status(tr("Cancelling\u2026"));
}

void MesherPanel::onFinished() {
  updateEnabled();
  emit meshingChanged(false);
  MeshResult& r = *job_->result();
  const QLocale locale;
  switch (r.status) {
    case MeshResult::Status::Ok: {
      auto mesh = std::make_shared<const TriMesh>(std::move(r.mesh));
      const QString text =
          tr("%1 triangles, %2 points in %3 s")
              .arg(locale.toString(mesh->numTriangles()), locale.toString(mesh->numPoints()),
                   QString::number(job_->seconds(), 'f', 2));
      document_.undoStack()->push(new SetMeshCommand(document_, tr("Mesh"), std::move(mesh),
                                                     job_->source(), partitionOf(r)));
      // The text belongs to the mesh as the document holds it.
      showResult(text, document_.mesh());
      emit status(tr("Meshed: %1").arg(text));
      return;
    }
    case MeshResult::Status::Cancelled:
      showResult(tr("Cancelled."));
      emit status(tr("Meshing cancelled."));
      return;
    case MeshResult::Status::InvalidDomain:
      showResult(tr("The domain is not valid."));
      emit status(tr("Meshing refused: the domain is not valid (see Problems)."));
      emit failed(MeshFailure::describe(r, document_.domain().idBase));
      return;
    case MeshResult::Status::Failed: {
      const QString message =
          r.error ? QString::fromStdString(r.error->message) : tr("unknown error");
      showResult(tr("Failed: %1").arg(message));
      emit status(tr("Meshing failed: %1").arg(message));
      emit failed(MeshFailure::describe(r, document_.domain().idBase));
      return;
    }
  }
}

}  // namespace fm::ui
