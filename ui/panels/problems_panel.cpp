#include "ui/panels/problems_panel.h"

#include <QLabel>
#include <QListWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/view/coordinate_text.h"

namespace fm::ui {

ProblemsPanel::ProblemsPanel(QWidget* parent) : QWidget(parent) {
  header_ = new QLabel;
  list_ = new QListWidget;
  list_->setObjectName("problemsList");
  list_->setWordWrap(true);
  list_->setToolTip(tr("Click a problem to show where it is"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(header_);
  layout->addWidget(list_, 1);
  connect(list_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
    const int i = item->data(Qt::UserRole).toInt();
    if (i >= 0 && i < static_cast<int>(issues_.size()))
      emit issueActivated(issues_[static_cast<size_t>(i)]);
  });
  setIssues({});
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
  const int warnings = static_cast<int>(issues_.size()) - errors;
  if (issues_.empty())
    header_->setText(tr("No problems: the domain can be meshed."));
  else
    header_->setText(tr("%n error(s)", nullptr, errors) + QStringLiteral(", ") +
                     tr("%n warning(s)", nullptr, warnings));
}

}  // namespace fm::ui
