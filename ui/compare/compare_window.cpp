#include "ui/compare/compare_window.h"

#include <QDir>
#include <QEventLoop>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/compare/camera_link.h"
#include "ui/compare/compare_side.h"
#include "ui/compare/compare_table.h"
#include "ui/document/document.h"
#include "ui/panels/overlaid_histogram.h"
#include "ui/view/vtk_view.h"

namespace fm::ui {

namespace {

// Two colours apart from the quality scale's reds, yellows and blues (ColorBrewer Dark2).
const QColor kSideColours[2] = {QColor(0x1b, 0x9e, 0x77), QColor(0x75, 0x70, 0xb3)};

QColor translucent(QColor c) {
  c.setAlpha(140);
  return c;
}

}  // namespace

CompareWindow::CompareWindow(Document& document, QWidget* parent)
    : QWidget(parent, Qt::Window), document_(document) {
  setObjectName("compareWindow");
  setWindowTitle(tr("Compare meshers \u2014 FrontMesh"));
  resize(1280, 800);

  meshButton_ = new QPushButton(tr("Mesh both"));
  meshButton_->setObjectName("primaryButton");
  meshButton_->setToolTip(tr("Mesh the document's domain as it is now on both sides"));
  cancelButton_ = new QPushButton(QIcon(":/icons/cancel.svg"), tr("Cancel"));
  cancelButton_->setToolTip(tr("Stop the running meshers"));
  exportButton_ = new QPushButton(tr("Export PNG\u2026"));
  exportButton_->setObjectName("compareExportButton");
  exportButton_->setToolTip(tr("Save the whole compare view as one image"));
  notice_ = new QLabel;
  notice_->setObjectName("compareNotice");
  notice_->setWordWrap(true);
  auto* bar = new QHBoxLayout;
  bar->addWidget(notice_, 1);
  bar->addWidget(meshButton_);
  bar->addWidget(cancelButton_);
  bar->addWidget(exportButton_);

  auto* views = new QSplitter(Qt::Horizontal);
  views->setChildrenCollapsible(false);
  for (int i = 0; i < 2; ++i) {
    sides_[i] = new CompareSide(kSideColours[i]);
    views->addWidget(sides_[i]);
  }
  link_ = new CameraLink(sides_[0]->view(), sides_[1]->view(), this);

  histogram_ = new OverlaidHistogram;
  histogram_->setObjectName("compareHistogram");
  histogram_->setThreshold(kComparePoorRho);
  histogram_->setAxisTitle(tr("radius ratio \u03c1 (1: equilateral)"));
  histogram_->setToolTip(
      tr("Radius ratio of both meshes' triangles; heights grow with the "
         "square root of the count"));
  table_ = new CompareTable;
  auto* figures = new QHBoxLayout;
  figures->addWidget(histogram_, 3);
  figures->addWidget(table_, 2);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(bar);
  layout->addWidget(views, 1);
  layout->addLayout(figures);

  setSides({CompareChoice::AdvancingFront}, {CompareChoice::Ruppert});
  for (int i = 0; i < 2; ++i) {
    connect(sides_[i], &CompareSide::finished, this, [this, i] { onSideFinished(i); });
    connect(sides_[i], &CompareSide::optionsEdited, this, [this, i] {
      sides_[i]->cancel();
      queue(i);
    });
  }
  connect(meshButton_, &QPushButton::clicked, this, &CompareWindow::meshBoth);
  connect(cancelButton_, &QPushButton::clicked, this, &CompareWindow::cancel);
  connect(exportButton_, &QPushButton::clicked, this, &CompareWindow::exportWithDialog);
  auto domainEdited = [this] {
    for (CompareSide* s : sides_) s->setStale(true);
    notice_->setStyleSheet(QStringLiteral("color: #b35900;"));
    notice_->setText(
        tr("The domain has changed since these meshes were made: Mesh both to "
           "compare it as it is now."));
  };
  connect(&document_, &Document::domainChanged, this, domainEdited);
  connect(&document_, &Document::verticesMoved, this, domainEdited);
  connect(&document_, &Document::targetSizesChanged, this, domainEdited);
  showTitle();
  updateFigures();
  updateEnabled();
}

CompareWindow::~CompareWindow() = default;

void CompareWindow::showTitle() {
  notice_->setStyleSheet(QString());
  notice_->setText(tr("<b>%1</b> meshed by two meshers; pan and zoom move both views.")
                       .arg(document_.displayName().toHtmlEscaped()));
}

void CompareWindow::showBox(const BBox& box) {
  box_ = box;
  if (!box_.empty()) sides_[0]->view().fitTo(box_);
}

CompareWindow* CompareWindow::showFor(Document& document, QWidget* owner) {
  auto* window = owner->findChild<CompareWindow*>(QString(), Qt::FindDirectChildrenOnly);
  if (!window) window = new CompareWindow(document, owner);
  window->show();
  window->raise();
  window->activateWindow();
  if (!window->isMeshing() && !window->side(0).hasResult() && !window->side(1).hasResult())
    window->meshBoth();
  return window;
}

void CompareWindow::setSides(const CompareSideOptions& first, const CompareSideOptions& second) {
  sides_[0]->setOptions(first);
  sides_[1]->setOptions(second);
  updateFigures();
}

void CompareWindow::meshBoth() {
  for (CompareSide* s : sides_) s->cancel();
  showTitle();
  fitPending_ = true;
  queue(0);
  queue(1);
}

void CompareWindow::queue(int side) {
  if (std::find(queue_.begin(), queue_.end(), side) == queue_.end()) queue_.push_back(side);
  meshNext();
}

void CompareWindow::meshNext() {
  // One run at a time; a cancelled run reports its end first.
  if (sides_[0]->isRunning() || sides_[1]->isRunning()) return;
  while (!queue_.empty()) {
    const int next = queue_.front();
    queue_.pop_front();
    if (sides_[next]->start(document_.domain(), document_.options())) break;
  }
  updateEnabled();
}

void CompareWindow::cancel() {
  queue_.clear();
  for (CompareSide* s : sides_) s->cancel();
}

bool CompareWindow::isMeshing() const {
  return !queue_.empty() || sides_[0]->isRunning() || sides_[1]->isRunning();
}

void CompareWindow::onSideFinished(int) {
  updateFigures();
  meshNext();
  if (isMeshing()) return;
  if (fitPending_) {
    fitPending_ = false;
    if (box_.empty())
      sides_[0]->view().fitToData();
    else
      sides_[0]->view().fitTo(box_);
  }
  updateEnabled();
  emit meshed();
}

void CompareWindow::updateFigures() {
  std::vector<OverlaidHistogram::Series> series;
  for (int i = 0; i < 2; ++i) {
    const CompareSide& s = *sides_[i];
    table_->setSide(i, s.label(), s.colour(), s.stats());
    if (s.mesh())
      series.push_back({s.histogram(), translucent(s.colour()), s.colour().darker(130), s.label()});
  }
  histogram_->setSeries(std::move(series));
}

void CompareWindow::updateEnabled() {
  cancelButton_->setEnabled(isMeshing());
}

bool CompareWindow::meshAndWait() {
  meshBoth();
  QEventLoop loop;
  connect(this, &CompareWindow::meshed, &loop, &QEventLoop::quit);
  if (isMeshing()) loop.exec();
  return sides_[0]->mesh() && sides_[1]->mesh();
}

QImage CompareWindow::image() {
  for (CompareSide* s : sides_) s->view().settle();
  return grab().toImage();
}

bool CompareWindow::exportImage(const QString& path) {
  return image().save(path, "PNG");
}

void CompareWindow::exportWithDialog() {
  QString path = QFileDialog::getSaveFileName(
      this, tr("Export the comparison"), QStringLiteral("compare.png"), tr("PNG images (*.png)"));
  if (path.isEmpty()) return;
  if (!path.endsWith(QStringLiteral(".png"), Qt::CaseInsensitive)) path += QStringLiteral(".png");
  if (!exportImage(path))
    QMessageBox::warning(this, tr("Export failed"),
                         tr("Cannot write the image to %1.").arg(QDir::toNativeSeparators(path)));
}

}  // namespace fm::ui
