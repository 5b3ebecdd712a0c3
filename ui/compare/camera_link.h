#pragma once

#include <QObject>

namespace fm::ui {

class VtkView;

// Keeps two views on the same world window: a pan or zoom in either moves the other to the same
// centre and scale. Both views should show the same world (two meshes of one domain).
class CameraLink : public QObject {
  Q_OBJECT

 public:
  CameraLink(VtkView& first, VtkView& second, QObject* parent = nullptr);

 private:
  void follow(const VtkView& from, VtkView& to);

  bool following_ = false;
};

}  // namespace fm::ui
