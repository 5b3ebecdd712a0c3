#include "ui/panels/problems_panel.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/view/coordinate_text.h"

namespace fm::ui {

ProblemsPanel::ProblemsPanel(QAction* repair, QWidget* parent) : QWidget(parent) {
  header_ = new QLabel;
  header_->setWordWrap(true);
  list_ = new QListWidget;
  list_->setObjectName("problemsList");
  list_->setWordWrap(true);
  list_->setToolTip(tr("Click a problem to show where it is"));
  repairHeader_ = new QLabel;
  repairHeader_->setObjectName("repairHeader");
  repairHeader_->setWordWrap(true);
  repairList_ = new QListWidget;
  repairList_->setObjectName("repairList");
  repairList_->setWordWrap(true);
  repairList_->setToolTip(tr("Click a change to show where the repair made it"));
  auto* top = new QHBoxLayout;
  top->addWidget(header_, 1);
  if (repair) {
    auto* button = new QToolButton;
    button->setObjectName("repairButton");
    button->setDefaultAction(repair);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    top->addWidget(button, 0, Qt::AlignTop);
  }
  tolerance_ = new QDoubleSpinBox;
  tolerance_->setObjectName("repairToleranceBox");
  tolerance_->setDecimals(6);
  tolerance_->setRange(0.0, 1e9);
  tolerance_->setSingleStep(0.001);
  tolerance_->setSpecialValueText(tr("None"));
  tolerance_->setToolTip(
      tr("Repair joins two loose ends closer than this with a segment, closing the gap between "
         "them (None: no gap is closed; an open constraint's ends are loose ends too)"));
  auto* toleranceRow = new QHBoxLayout;
  auto* toleranceLabel = new QLabel(tr("Close gaps under"));
  toleranceLabel->setBuddy(tolerance_);
  toleranceRow->addWidget(toleranceLabel);
  toleranceRow->addWidget(tolerance_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addLayout(toleranceRow);
  layout->addWidget(list_, 2);
  layout->addWidget(repairHeader_);
  layout->addWidget(repairList_, 1);
  // Takes the room the lists leave when they are hidden.
  layout->addStretch(0);
  connect(list_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
    const int i = item->data(Qt::UserRole).toInt();
    if (i >= 0 && i < static_cast<int>(issues_.size()))
      emit issueActivated(issues_[static_cast<size_t>(i)]);
  });
  connect(repairList_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
    const int i = item->data(Qt::UserRole).toInt();
    if (i >= 0 && i < static_cast<int>(changes_.size()))
      emit repairChangeActivated(changes_[static_cast<size_t>(i)]);
  });
  setIssues({});
  setRepairChanges({});
}

double ProblemsPanel::repairTolerance() const {
  return tolerance_->value();
}

void ProblemsPanel::setRepairTolerance(double tolerance) {
  tolerance_->setValue(tolerance);
}

int ProblemsPanel::count() const {
  return static_cast<int>(issues_.size());
}

void ProblemsPanel::setIssues(const std::vector<DomainIssue>& issues, int idBase,
                              double worldPerPixel) {
  issues_ = issues;
  std::stable_sort(issues_.begin(), issues_.end(), [](const DomainIssue& a, const DomainIssue& b) {
    return a.severity == DomainIssue::Severity::Error && b.severity != DomainIssue::Severity::Error;
  });
  list_->clear();
  auto describe = [&](const DomainIssue& issue) {
    const QString text = QString::fromStdString(issue.message(idBase));
    return worldPerPixel > 0 ? roundCoordinates(text, worldPerPixel) : text;
  };
  int errors = 0;
  for (size_t i = 0; i < issues_.size(); ++i) {
    const DomainIssue& issue = issues_[i];
    const bool error = issue.severity == DomainIssue::Severity::Error;
    errors += error;
    auto* item = new QListWidgetItem(QIcon(error ? ":/icons/problems.svg" : ":/icons/marker.svg"),
                                     describe(issue));
    item->setData(Qt::UserRole, static_cast<int>(i));
    if (!error) item->setForeground(QColor(0x8a, 0x5a, 0x00));
    list_->addItem(item);
  }
  // An empty list would only take room from the repair's changes.
  list_->setVisible(!issues_.empty());
  const int warnings = static_cast<int>(issues_.size()) - errors;
  if (issues_.empty())
    header_->setText(tr("No problems: the domain can be meshed."));
  else
    header_->setText(tr("%n error(s)", nullptr, errors) + QStringLiteral(", ") +
                     tr("%n warning(s)", nullptr, warnings));
}

void ProblemsPanel::setRepairChanges(const std::vector<RepairChange>& changes, int idBase,
                                     double worldPerPixel) {
  changes_ = changes;
  repairList_->clear();
  for (size_t i = 0; i < changes_.size(); ++i) {
    const QString text = QString::fromStdString(changes_[i].message(idBase));
    auto* item =
        new QListWidgetItem(worldPerPixel > 0 ? roundCoordinates(text, worldPerPixel) : text);
    item->setData(Qt::UserRole, static_cast<int>(i));
    repairList_->addItem(item);
  }
  repairHeader_->setText(
      changes_.size() == 1
          ? tr("The repair made 1 change (numbered as before it):")
          : tr("The repair made %1 changes (numbered as before it):").arg(changes_.size()));
  repairHeader_->setVisible(!changes_.empty());
  repairList_->setVisible(!changes_.empty());
}

}  // namespace fm::ui
