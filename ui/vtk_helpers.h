#pragma once

#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkTextProperty.h>

#include <QColor>
#include <QFileInfo>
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

}  // namespace fm::ui
