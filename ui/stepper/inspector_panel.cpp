#include "ui/stepper/inspector_panel.h"

#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPixmap>
#include <QTableView>
#include <QTableWidget>
#include <QVBoxLayout>

#include "core/quality/triangle_quality.h"
#include "ui/stepper/front_step_phase.h"
#include "ui/stepper/step_text_box.h"

namespace fm::ui {

namespace {

QIcon swatch(const QColor& colour) {
  QPixmap pixmap(12, 12);
  pixmap.fill(Qt::transparent);
  QPainter p(&pixmap);
  p.setRenderHint(QPainter::Antialiasing);
  p.setBrush(colour);
  p.setPen(colour.darker(150));
  p.drawEllipse(1, 1, 10, 10);
  return QIcon(pixmap);
}

QTableWidgetItem* item(const QString& text, Qt::Alignment alignment = Qt::AlignRight) {
  auto* i = new QTableWidgetItem(text);
  i->setTextAlignment(alignment | Qt::AlignVCenter);
  i->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
  return i;
}

}  // namespace

void StepHistoryModel::setMesh(const TriMesh* mesh, int steps) {
  const int rows = mesh ? std::min(steps, mesh->numTriangles()) : 0;
  if (mesh == mesh_ && rows == steps_) return;
  // A step adds a row, a step back takes one off: the view only lays out the rows that changed
  // (a reset would lay out the whole table again at every step).
  if (mesh == mesh_ && mesh_ && rows > steps_) {
    beginInsertRows({}, steps_, rows - 1);
    steps_ = rows;
    endInsertRows();
  } else if (mesh == mesh_ && mesh_) {
    beginRemoveRows({}, rows, steps_ - 1);
    steps_ = rows;
    endRemoveRows();
  } else {
    beginResetModel();
    mesh_ = mesh;
    steps_ = rows;
    endResetModel();
  }
}

int StepHistoryModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : steps_;
}

int StepHistoryModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : 4;
}

QVariant StepHistoryModel::data(const QModelIndex& index, int role) const {
  if (!mesh_ || !index.isValid() || index.row() >= steps_) return {};
  if (role == Qt::TextAlignmentRole) return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole) return {};
  const Triangle& t = mesh_->triangle(index.row());
  switch (index.column()) {
    case 0:
      return index.row() + 1;
    case 1:
      return QStringLiteral("%1\u2192%2").arg(t[0]).arg(t[1]);
    case 2:
      return t[2];
    case 3:
      return QString::number(
          radiusRatio(mesh_->point(t[0]), mesh_->point(t[1]), mesh_->point(t[2])), 'f', 3);
  }
  return {};
}

QVariant StepHistoryModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case 0:
      return tr("Step");
    case 1:
      return tr("Base AB");
    case 2:
      return tr("Apex C");
    case 3:
      return tr("\u03c1");
  }
  return {};
}

InspectorPanel::InspectorPanel(QWidget* parent) : QWidget(parent) {
  summary_ = new StepTextBox(6);
  summary_->label()->setObjectName("inspectorSummary");
  table_ = new QTableWidget(0, 6);
  table_->setObjectName("candidateTable");
  table_->setHorizontalHeaderLabels(
      {tr("#"), tr("Vertex"), tr("x"), tr("y"), tr("Verdict"), tr("Score")});
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  // Every column as wide as its contents (the verdict must stay readable): a narrow dock scrolls
  // sideways instead of eliding it.
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setTextElideMode(Qt::ElideNone);
  table_->setMinimumHeight(180);
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    const auto rows = table_->selectionModel()->selectedRows();
    selected_ = rows.isEmpty() ? -1 : rows.front().row();
    emit candidateSelected(selected_);
  });
  historyModel_ = new StepHistoryModel(this);
  history_ = new QTableView;
  history_->setObjectName("stepHistory");
  history_->setModel(historyModel_);
  history_->verticalHeader()->hide();
  history_->verticalHeader()->setDefaultSectionSize(history_->fontMetrics().height() + 4);
  history_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  history_->setSelectionBehavior(QAbstractItemView::SelectRows);
  history_->setSelectionMode(QAbstractItemView::SingleSelection);
  history_->setToolTip(tr("Every step taken so far; double-click one to go back to it"));
  history_->setMinimumHeight(120);
  connect(history_, &QTableView::activated, this,
          [this](const QModelIndex& index) { emit stepRequested(index.row() + 1); });
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(summary_);
  layout->addWidget(table_, 2);
  layout->addWidget(new QLabel(tr("Steps taken")));
  layout->addWidget(history_, 1);
  clear();
}

QString InspectorPanel::summary() const {
  return summary_->text();
}

int InspectorPanel::rowCount() const {
  return table_->rowCount();
}

void InspectorPanel::showStep(const FrontStep* step, const TriMesh* mesh, int steps) {
  historyModel_->setMesh(mesh, steps);
  if (steps > 0) history_->scrollToBottom();
  const QSignalBlocker blocker(table_);
  selected_ = -1;
  table_->clearSelection();
  if (!step) {
    summary_->setText(tr("No step yet."));
    table_->setRowCount(0);
    return;
  }
  const auto [a, b] = step->base;
  double length = 0.0;
  if (mesh && a >= 0 && b >= 0 && a < mesh->numPoints() && b < mesh->numPoints())
    length = (mesh->point(b) - mesh->point(a)).norm();
  QStringList radii;
  for (double r : step->radii) radii << QString::number(r, 'g', 4);
  QString apex = step->newVertex ? tr("new vertex %1").arg(step->chosen)
                                 : tr("existing node %1").arg(step->chosen);
  if (step->fallback) apex += tr(", by the fallback");
  summary_->setText(tr("<b>Step %1</b> (triangle %2)<br>Base edge %3\u2192%4, length %5<br>"
                       "\u03b4 tried: %6<br>Apex: %7<br>Front after the step: %8 edges")
                        .arg(step->step + 1)
                        .arg(step->triangleId)
                        .arg(a)
                        .arg(b)
                        .arg(length, 0, 'g', 5)
                        .arg(radii.isEmpty() ? tr("(not recorded)") : radii.join(", "))
                        .arg(apex)
                        .arg(step->frontSize));
  table_->setRowCount(static_cast<int>(step->candidates.size()));
  for (int row = 0; row < table_->rowCount(); ++row) {
    const Candidate& c = step->candidates[static_cast<size_t>(row)];
    table_->setItem(row, 0, item(QString::number(row + 1)));
    table_->setItem(row, 1, item(c.vertex < 0 ? tr("Opt (new)") : QString::number(c.vertex)));
    table_->setItem(row, 2, item(QString::number(c.position.x(), 'g', 5)));
    table_->setItem(row, 3, item(QString::number(c.position.y(), 'g', 5)));
    auto* verdict = item(verdictTitle(c.verdict), Qt::AlignLeft);
    verdict->setIcon(swatch(verdictColour(c.verdict)));
    if (c.verdict == Verdict::Accepted) {
      QFont bold = verdict->font();
      bold.setBold(true);
      verdict->setFont(bold);
    }
    table_->setItem(row, 4, verdict);
    const bool scored = c.verdict != Verdict::IsBaseVertex && c.verdict != Verdict::Inverted;
    table_->setItem(row, 5, item(scored ? QString::number(c.score, 'f', 4) : QString("\u2014")));
  }
}

}  // namespace fm::ui
