#pragma once

#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <QColor>
#include <QFileInfo>
#include <QSizeF>
#include <QString>
#include <array>

// Small conversions between Qt colours and VTK properties.
namespace fm::ui {

inline std::array<double, 3> rgb(const QColor& c) {
  return {c.redF(), c.greenF(), c.blueF()};
}

inline void setColour(vtkProperty* p, const QColor& c) {
  p->SetColor(c.redF(), c.greenF(), c.blueF());
}
inline void setColour(vtkProperty2D* p, const QColor& c) {
  p->SetColor(c.redF(), c.greenF(), c.blueF());
}
inline void setColour(vtkTextProperty* p, const QColor& c) {
  p->SetColor(c.redF(), c.greenF(), c.blueF());
}

// VTK's built-in fonts have no Greek letters (rho, delta): use DejaVu Sans when it is installed.
inline void useUnicodeFont(vtkTextProperty* p) {
  const char* file = p->GetBold() ? "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf"
                                  : "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  if (!QFileInfo::exists(file)) return;
  p->SetFontFamily(VTK_FONT_FILE);
  p->SetFontFile(file);
}

// The room `text` takes drawn with `p`, in logical pixels: font sizes are in points, and the view's
// render window has 72 dots per inch per device pixel ratio (a point is a logical pixel).
inline QSizeF textSize(vtkTextProperty* p, const QString& text, double devicePixelRatio) {
  int box[4] = {0, 0, 0, 0};
  vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
  const int dpi = static_cast<int>(72.0 * devicePixelRatio + 0.5);
  if (!renderer || !renderer->GetBoundingBox(p, vtkStdString(text.toStdString()), box, dpi))
    return {};
  return {(box[1] - box[0] + 1) / devicePixelRatio, (box[3] - box[2] + 1) / devicePixelRatio};
}

}  // namespace fm::ui
