#include "ui/main_window.h"

#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkVersion.h>

#include <QLabel>

namespace fm::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("FrontMesh");
  vtkNew<vtkRenderer> renderer;
  auto* label = new QLabel(tr("FrontMesh (VTK %1)").arg(vtkVersion::GetVTKVersion()), this);
  label->setAlignment(Qt::AlignCenter);
  setCentralWidget(label);
  resize(1200, 800);
}

}  // namespace fm::ui
