#pragma once

#include <QWidget>
#include <vector>

#include "core/domain/domain_issue.h"

class QLabel;
class QListWidget;

namespace fm::ui {

// The Problems dock: the live validation's findings, errors first; clicking one shows where.
class ProblemsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ProblemsPanel(QWidget* parent = nullptr);

  // idBase: the domain's, so that ids read as in its file.
  // worldPerPixel: the view's scale, to which the messages' coordinates are rounded (0: exact).
  void setIssues(const std::vector<DomainIssue>& issues, int idBase = 0,
                 double worldPerPixel = 0.0);
  int count() const;

 signals:
  void issueActivated(const fm::DomainIssue& issue);

 private:
  QLabel* header_;
  QListWidget* list_;
  std::vector<DomainIssue> issues_;
};

}  // namespace fm::ui
