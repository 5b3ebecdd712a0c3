#pragma once

#include <QWidget>
#include <vector>

#include "core/front/front_check.h"

class QAction;
class QCheckBox;
class QLabel;
class QListWidget;

namespace fm::ui {

// The Front debugger dock: the front problems found so far in this session (crossing edges,
// unbalanced nodes, fallbacks, a stalled front), "Halt on problem", and the buttons that load a
// CLI trace and save or load a front state. Activating a problem shows it in the view.
class DebuggerPanel : public QWidget {
  Q_OBJECT

 public:
  // actions: load trace, save front, load front.
  explicit DebuggerPanel(const QList<QAction*>& actions, QWidget* parent = nullptr);

  bool haltOnProblem() const;
  void setHaltOnProblem(bool on);
  void showProblems(const std::vector<FrontProblem>& problems, std::int64_t position);
  QListWidget* list() const { return list_; }

 signals:
  void problemActivated(int index);
  void haltChanged(bool on);

 private:
  QCheckBox* halt_;
  QListWidget* list_;
  QLabel* status_;
  size_t shown_ = 0;
};

}  // namespace fm::ui
