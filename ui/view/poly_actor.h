#pragma once

#include <vtkNew.h>

#include <QColor>
#include <vector>

#include "core/geometry/vec2.h"

class vtkActor;
class vtkCellArray;
class vtkPoints;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;

namespace fm::ui {

// One flat-coloured VTK actor of points, line segments or triangles at a fixed depth: the
// building block of the overlay-like layers. Its points are either shared with other actors
// (setSharedPoints) or its own (setGeometry). Sizes are in logical pixels; call
// setDevicePixelRatio when it changes.
class PolyActor {
 public:
  enum class Kind { Points = 1, Lines = 2, Triangles = 3 };

  PolyActor(Kind kind, const QColor& colour, double depth);
  ~PolyActor();
  PolyActor(const PolyActor&) = delete;
  PolyActor& operator=(const PolyActor&) = delete;

  vtkActor* actor() const { return actor_; }
  void addTo(vtkRenderer* renderer) const;
  void removeFrom(vtkRenderer* renderer) const;

  void setSharedPoints(vtkPoints* points);
  // Cells as flat point ids, (1, 2 or 3 per cell by kind).
  void setCells(const std::vector<int>& ids);
  // Own points and cells.
  void setGeometry(const std::vector<Vec2>& points, const std::vector<int>& ids);
  void clear();
  bool empty() const;
  // Tells VTK the shared points changed.
  void pointsModified();

  void setColour(const QColor& colour);
  void setSize(double logicalPixels);  // point size or line width
  void setDevicePixelRatio(double dpr);
  void setVisible(bool visible);
  void setOpacity(double opacity);

 private:
  void applySize();

  Kind kind_;
  vtkNew<vtkPolyData> data_;
  vtkNew<vtkCellArray> cells_;
  vtkNew<vtkPolyDataMapper> mapper_;
  vtkNew<vtkActor> actor_;
  double size_ = 1.0;
  double dpr_ = 1.0;
  bool visible_ = true;
};

}  // namespace fm::ui
