#pragma once

#include <vtkNew.h>

#include <QColor>

class vtkActor2D;
class vtkCellArray;
class vtkPoints;
class vtkPolyData;
class vtkPolyDataMapper2D;
class vtkTextProperty;
class vtkUnsignedCharArray;

namespace fm::ui {

// Filled screen-fixed rectangles in one 2D actor, each in its own colour (with alpha): the
// backings, swatches, scales and ticks of the view's legends. Coordinates are display pixels,
// y up, as VTK's 2D actors take them.
class ScreenRectangles {
 public:
  ScreenRectangles();
  ~ScreenRectangles();
  ScreenRectangles(const ScreenRectangles&) = delete;
  ScreenRectangles& operator=(const ScreenRectangles&) = delete;

  vtkActor2D* actor() const { return actor_; }
  void clear();
  void add(double x0, double y0, double x1, double y1, const QColor& colour);
  // Call after the last add of a rebuild: the actor then draws them.
  void commit();

 private:
  vtkNew<vtkPoints> points_;
  vtkNew<vtkCellArray> cells_;
  vtkNew<vtkUnsignedCharArray> colours_;
  vtkNew<vtkPolyData> data_;
  vtkNew<vtkPolyDataMapper2D> mapper_;
  vtkNew<vtkActor2D> actor_;
};

// The legends' text: the theme's text colour, no shadow, upright, Arial with a Unicode
// fallback, centred vertically on its display position; `size` in points (the render window's
// dots per inch carry the device pixel ratio).
void styleLegendText(vtkTextProperty* p, bool bold, int size);

}  // namespace fm::ui
