// frontmesh: the interactive editor.
#include <QApplication>
#include <QSurfaceFormat>

#include "ui/main_window.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("FrontMesh");
  QApplication::setOrganizationName("FrontMesh");
  fm::ui::MainWindow window;
  window.show();
  return app.exec();
}
