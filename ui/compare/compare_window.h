#pragma once

#include <QImage>
#include <QWidget>
#include <deque>

#include "core/geometry/bbox.h"
#include "ui/compare/compare_choice.h"

class QLabel;
class QPushButton;

namespace fm::ui {

class CameraLink;
class CompareSide;
class CompareTable;
class Document;
class OverlaidHistogram;

// View > Compare: the document's domain meshed by two meshers side by side, in two views whose
// cameras move together, their radius-ratio histograms overlaid below, and a table of their
// figures. It meshes copies of the domain, one side after the other (so each run has the
// machine to itself for its time), and never changes the document.
class CompareWindow : public QWidget {
  Q_OBJECT

 public:
  explicit CompareWindow(Document& document, QWidget* parent = nullptr);
  ~CompareWindow() override;

  // The compare window of `owner` (made the first time), shown and raised; it meshes when it
  // has nothing to show yet.
  static CompareWindow* showFor(Document& document, QWidget* owner);

  void setSides(const CompareSideOptions& first, const CompareSideOptions& second);
  // The world box both views show once meshed (empty: the whole domain).
  void showBox(const BBox& box);
  // Meshes the document's domain as it is now on both sides.
  void meshBoth();
  void cancel();
  bool isMeshing() const;
  // meshBoth, then waits for both runs (the command line); true when both made a mesh.
  bool meshAndWait();

  CompareSide& side(int index) { return *sides_[index]; }
  CompareTable& table() { return *table_; }
  OverlaidHistogram& histogram() { return *histogram_; }

  // The whole view as one image, and written to a PNG (false, with a message, when it cannot).
  QImage image();
  bool exportImage(const QString& path);

 signals:
  // Both sides have finished their runs.
  void meshed();

 private:
  void queue(int side);
  void meshNext();
  void onSideFinished(int side);
  void updateFigures();
  void updateEnabled();
  void exportWithDialog();
  void showTitle();

  Document& document_;
  CompareSide* sides_[2] = {nullptr, nullptr};
  CameraLink* link_ = nullptr;
  OverlaidHistogram* histogram_ = nullptr;
  CompareTable* table_ = nullptr;
  QLabel* notice_ = nullptr;
  QPushButton* meshButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QPushButton* exportButton_ = nullptr;
  std::deque<int> queue_;   // sides waiting to mesh
  bool fitPending_ = true;  // fit the views once the new meshes are in
  BBox box_;
};

}  // namespace fm::ui
