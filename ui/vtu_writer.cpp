#include "ui/vtu_writer.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "core/quality/triangle_quality.h"

namespace fm::ui {

bool writeVtu(const TriMesh& mesh, const std::string& path, std::string* error) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.numPoints());
  for (int i = 0; i < mesh.numPoints(); ++i)
    points->SetPoint(i, mesh.point(i).x(), mesh.point(i).y(), 0.0);

  const vtkIdType nt = mesh.numTriangles();
  vtkNew<vtkTypeInt64Array> connectivity;
  connectivity->SetNumberOfValues(3 * nt);
  vtkNew<vtkDoubleArray> rho;
  rho->SetName("radius_ratio");
  rho->SetNumberOfValues(nt);
  vtkNew<vtkDoubleArray> minAngle;
  minAngle->SetName("min_angle");
  minAngle->SetNumberOfValues(nt);
  vtkNew<vtkIntArray> tags;
  tags->SetName("tag");
  tags->SetNumberOfValues(nt);
  const bool hasTags = mesh.tags.size() == mesh.triangles.size();
  for (vtkIdType t = 0; t < nt; ++t) {
    const Triangle& tri = mesh.triangle(static_cast<int>(t));
    for (int c = 0; c < 3; ++c) connectivity->SetValue(3 * t + c, tri[static_cast<size_t>(c)]);
    const Vec2& a = mesh.point(tri[0]);
    const Vec2& b = mesh.point(tri[1]);
    const Vec2& c = mesh.point(tri[2]);
    rho->SetValue(t, radiusRatio(a, b, c));
    minAngle->SetValue(t, minAngleDegrees(a, b, c));
    tags->SetValue(t, hasTags ? mesh.tags[static_cast<size_t>(t)] : 0);
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(3, connectivity);

  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->SetCells(VTK_TRIANGLE, cells);
  grid->GetCellData()->AddArray(rho);
  grid->GetCellData()->AddArray(minAngle);
  grid->GetCellData()->AddArray(tags);
  grid->GetCellData()->SetActiveScalars("radius_ratio");

  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) {
    if (error) *error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace fm::ui
