#pragma once

#include <QWidget>
#include <vector>

#include "core/domain/domain_issue.h"
#include "core/domain/repair.h"

class QAction;
class QDoubleSpinBox;
class QLabel;
class QListWidget;

namespace fm::ui {

// The Problems dock: the live validation's findings, errors first; clicking one shows where.
// Its Repair button (the window's Repair action) fixes what it can in one undo step, and the
// changes the repair made are listed under the problems until the domain changes again. Its gap
// tolerance (0 by default: no gap closed, as `frontmesh-cli repair` without --tolerance) is what
// the repair joins loose ends closer than.
class ProblemsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ProblemsPanel(QAction* repair = nullptr, QWidget* parent = nullptr);

  // idBase: the domain's, so that ids read as in its file.
  // worldPerPixel: the view's scale, to which the messages' coordinates are rounded (0: exact).
  void setIssues(const std::vector<DomainIssue>& issues, int idBase = 0,
                 double worldPerPixel = 0.0);
  int count() const;
  // The distance under which the repair joins two loose ends with a segment (0: never).
  double repairTolerance() const;
  void setRepairTolerance(double tolerance);

  // What the last repair changed, ids as in the domain before it.
  void setRepairChanges(const std::vector<RepairChange>& changes, int idBase = 0,
                        double worldPerPixel = 0.0);
  void clearRepairChanges() { setRepairChanges({}); }
  int repairChangeCount() const { return static_cast<int>(changes_.size()); }

 signals:
  void issueActivated(const fm::DomainIssue& issue);
  void repairChangeActivated(const fm::RepairChange& change);

 private:
  QLabel* header_;
  QListWidget* list_;
  QLabel* repairHeader_;
  QListWidget* repairList_;
  QDoubleSpinBox* tolerance_;
  std::vector<DomainIssue> issues_;
  std::vector<RepairChange> changes_;
};

}  // namespace fm::ui
