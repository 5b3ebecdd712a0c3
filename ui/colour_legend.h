#pragma once

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <QColor>
#include <QString>
#include <vector>

class vtkActor2D;
class vtkCellArray;
class vtkPoints;
class vtkPolyData;
class vtkPolyDataMapper2D;
class vtkRenderer;
class vtkTextActor;
class vtkUnsignedCharArray;

namespace fm::ui {

// A small screen-fixed legend of colour swatches and labels (the partition colouring's, in place
// of the colour bar): a title, then one row per entry, on a light backing.
class ColourLegend {
 public:
  struct Row {
    std::vector<QColor> swatch;  // drawn side by side in one swatch
    QString text;
  };

  ColourLegend();
  ~ColourLegend();
  ColourLegend(const ColourLegend&) = delete;
  ColourLegend& operator=(const ColourLegend&) = delete;

  void addTo(vtkRenderer* renderer);
  void removeFrom(vtkRenderer* renderer);
  void setContent(const QString& title, std::vector<Row> rows);
  const std::vector<Row>& rows() const { return rows_; }
  // Puts the legend's top right corner at (right, top), device pixels from the bottom left.
  void place(double right, double top, double devicePixelRatio);
  void setVisible(bool visible);
  bool isVisible() const { return visible_; }
  // Its size in logical pixels.
  static int width();
  int height() const;

 private:
  void rebuild();

  QString title_;
  std::vector<Row> rows_;
  vtkNew<vtkPoints> points_;
  vtkNew<vtkCellArray> cells_;
  vtkNew<vtkUnsignedCharArray> colours_;
  vtkNew<vtkPolyData> data_;
  vtkNew<vtkPolyDataMapper2D> mapper_;
  vtkNew<vtkActor2D> actor_;
  std::vector<vtkSmartPointer<vtkTextActor>> texts_;  // the title, then one per row
  vtkRenderer* renderer_ = nullptr;
  double right_ = 0.0;
  double top_ = 0.0;
  double dpr_ = 1.0;
  bool visible_ = true;
};

}  // namespace fm::ui
