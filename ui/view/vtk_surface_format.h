#pragma once

#include <QSurfaceFormat>

namespace fm::ui {

// The OpenGL context VTK's render window needs in our QOpenGLWidget: core profile 3.2 with depth
// and stencil buffers. Call before the QApplication exists, so that every widget gets it.
inline void useVtkSurfaceFormat() {
  QSurfaceFormat format;
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  QSurfaceFormat::setDefaultFormat(format);
}

}  // namespace fm::ui
