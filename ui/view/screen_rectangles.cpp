#include "ui/view/screen_rectangles.h"

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include "ui/style/colours.h"
#include "ui/view/vtk_helpers.h"

namespace fm::ui {

ScreenRectangles::ScreenRectangles() {
  colours_->SetNumberOfComponents(4);
  data_->SetPoints(points_);
  data_->SetPolys(cells_);
  data_->GetCellData()->SetScalars(colours_);
  mapper_->SetInputData(data_);
  mapper_->SetColorModeToDirectScalars();
  mapper_->SetScalarModeToUseCellData();
  actor_->SetMapper(mapper_);
}

ScreenRectangles::~ScreenRectangles() = default;

void ScreenRectangles::clear() {
  points_->SetNumberOfPoints(0);
  cells_->Reset();
  colours_->SetNumberOfTuples(0);
}

void ScreenRectangles::add(double x0, double y0, double x1, double y1, const QColor& colour) {
  const vtkIdType first = points_->GetNumberOfPoints();
  points_->InsertNextPoint(x0, y0, 0);
  points_->InsertNextPoint(x1, y0, 0);
  points_->InsertNextPoint(x1, y1, 0);
  points_->InsertNextPoint(x0, y1, 0);
  const vtkIdType ids[4] = {first, first + 1, first + 2, first + 3};
  cells_->InsertNextCell(4, ids);
  const unsigned char rgba[4] = {
      static_cast<unsigned char>(colour.red()), static_cast<unsigned char>(colour.green()),
      static_cast<unsigned char>(colour.blue()), static_cast<unsigned char>(colour.alpha())};
  colours_->InsertNextTypedTuple(rgba);
}

void ScreenRectangles::commit() {
  points_->Modified();
  cells_->Modified();
  colours_->Modified();
  data_->Modified();
}

void styleLegendText(vtkTextProperty* p, bool bold, int size) {
  setColour(p, colours::kText);
  p->ShadowOff();
  p->ItalicOff();
  p->SetBold(bold);
  p->SetFontFamilyToArial();
  useUnicodeFont(p);
  p->SetFontSize(size);
  p->SetVerticalJustificationToCentered();
}

}  // namespace fm::ui
