#include "ui/editor/pick_text.h"

#include <QCoreApplication>

#include "ui/view/coordinate_text.h"

namespace fm::ui {

namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("PickText", text);
}

QString pointText(const Vec2& p, double worldPerPixel) {
  return roundCoordinates(
      QStringLiteral("(%1, %2)")
          .arg(QString::number(p.x(), 'g', 17), QString::number(p.y(), 'g', 17)),
      worldPerPixel);
}

}  // namespace

QString pickText(const Domain& domain, const DomainPick& pick, double worldPerPixel) {
  const int base = domain.idBase;
  const int vertices = static_cast<int>(domain.vertices.size());
  switch (pick.kind) {
    case DomainPick::Kind::None:
      return {};
    case DomainPick::Kind::Vertex:
      if (pick.id < 0 || pick.id >= vertices) return {};
      return tr("vertex %1 %2")
          .arg(pick.id + base)
          .arg(pointText(domain.point(pick.id), worldPerPixel));
    case DomainPick::Kind::Hole:
      if (pick.id < 0 || pick.id >= static_cast<int>(domain.holes.size())) return {};
      return tr("hole %1 %2")
          .arg(pick.id + base)
          .arg(pointText(domain.holes[static_cast<size_t>(pick.id)], worldPerPixel));
    case DomainPick::Kind::Segment: {
      if (pick.id < 0 || pick.id >= static_cast<int>(domain.segments.size())) return {};
      const Segment& s = domain.segments[static_cast<size_t>(pick.id)];
      if (s.a < 0 || s.b < 0 || s.a >= vertices || s.b >= vertices) return {};
      return tr("segment %1: vertices %2 %3 and %4 %5")
          .arg(pick.id + base)
          .arg(s.a + base)
          .arg(pointText(domain.point(s.a), worldPerPixel))
          .arg(s.b + base)
          .arg(pointText(domain.point(s.b), worldPerPixel));
    }
  }
  return {};
}

}  // namespace fm::ui
