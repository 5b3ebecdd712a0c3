#pragma once

#include <QAbstractTableModel>
#include <QWidget>

#include "core/mesh/tri_mesh.h"
#include "core/operation/step_event.h"

class QLabel;
class QTableView;
class QTableWidget;

namespace fm::ui {

class StepTextBox;

// One row per step taken so far, read straight from the mesh: an advancing-front step makes
// triangle k = (A, B, C) on base edge AB, so the history costs nothing to keep and a 100k-step
// run lists instantly.
class StepHistoryModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  using QAbstractTableModel::QAbstractTableModel;
  void setMesh(const TriMesh* mesh, int steps);
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 private:
  const TriMesh* mesh_ = nullptr;
  int steps_ = 0;
};

// The Inspector dock: the current step's record. The step number, the base edge and its
// length, the radii tried, the front size, how the apex was found, and a table of every
// candidate (number, vertex, position, verdict, score); clicking a row highlights it in the view.
// Below, the history of the steps taken; activating one goes to it.
class InspectorPanel : public QWidget {
  Q_OBJECT

 public:
  explicit InspectorPanel(QWidget* parent = nullptr);

  // The step just taken (null: none), and the number of steps taken on `mesh`.
  void showStep(const FrontStep* step, const TriMesh* mesh, int steps = 0);
  void clear() { showStep(nullptr, nullptr); }
  QString summary() const;
  QTableWidget* table() const { return table_; }
  int rowCount() const;
  QTableView* history() const { return history_; }
  int historyRows() const { return historyModel_->rowCount(); }
  int selectedCandidate() const { return selected_; }

 signals:
  void candidateSelected(int candidate);  // -1: none
  void stepRequested(int step);           // go to the state after this many steps

 private:
  StepTextBox* summary_;
  QTableWidget* table_;
  QTableView* history_;
  StepHistoryModel* historyModel_;
  int selected_ = -1;
};

}  // namespace fm::ui
