#include "ui/stepper/delaunay_explanation.h"

#include <QCoreApplication>
#include <QLocale>

#include "core/quality/triangle_quality.h"

namespace fm::ui {

namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("DelaunayExplanation", text);
}

QString vertices(const std::array<int, 3>& t, int idBase) {
  return QStringLiteral("(%1, %2, %3)").arg(t[0] + idBase).arg(t[1] + idBase).arg(t[2] + idBase);
}

QString piece(int a, int b, int idBase) {
  return QStringLiteral("%1\u2013%2").arg(a + idBase).arg(b + idBase);
}

bool hasTriangle(const TriMesh& mesh, const std::array<int, 3>& t) {
  return mesh.hasPoint(t[0]) && mesh.hasPoint(t[1]) && mesh.hasPoint(t[2]);
}

QString cavityText(const InsertionStep& s) {
  if (s.cavity.empty() && s.fan.empty()) return {};
  return tr(": its cavity of %1 triangles became a fan of %2")
      .arg(s.cavity.size())
      .arg(s.fan.size());
}

}  // namespace

QString pointText(const Vec2& p) {
  return QStringLiteral("(%1, %2)").arg(p.x(), 0, 'g', 6).arg(p.y(), 0, 'g', 6);
}

QString explainDelaunayStep(const StepEvent& event, bool started, const TriMesh& mesh,
                            double minAngle, int idBase) {
  if (const auto* recovery = std::get_if<SegmentRecovery>(&event)) {
    if (recovery->removed.empty())
      return tr("Segment %1 (%2) is an edge of the triangulation already: marked constrained.")
          .arg(recovery->segment + idBase)
          .arg(piece(recovery->a, recovery->b, idBase));
    return tr("Recovered segment %1 (%2): the %3 triangles it crossed were replaced by %4 "
              "constrained Delaunay triangles on its two sides.")
        .arg(recovery->segment + idBase)
        .arg(piece(recovery->a, recovery->b, idBase))
        .arg(recovery->removed.size())
        .arg(recovery->added.size());
  }
  if (std::holds_alternative<std::monostate>(event))
    return started ? tr("Removed the triangles outside the domain and in its holes (a flood fill "
                        "that stops at the segments): %1 triangles remain.")
                         .arg(QLocale().toString(mesh.numTriangles()))
                   : tr("Start: one big triangle holds every input vertex; press Step to insert "
                        "them one at a time.");
  const auto* s = std::get_if<InsertionStep>(&event);
  if (!s) return {};
  const QString at = pointText(s->position);
  using Reason = InsertionStep::Reason;
  switch (s->reason) {
    case Reason::InputVertex:
      return tr("Input vertex %1 at %2%3.").arg(s->vertex + idBase).arg(at).arg(cavityText(*s));
    case Reason::EncroachedSegment:
      return tr("Split segment piece %1 at %2: a vertex lay inside its diametral circle "
                "(encroached it)%3.")
          .arg(piece(s->segment[0], s->segment[1], idBase))
          .arg(at)
          .arg(cavityText(*s));
    case Reason::RejectedCentre:
      return tr("The circumcentre %1 of triangle %2 would encroach on segment piece %3, so the "
                "piece was split instead, at %4%5.")
          .arg(pointText(s->centre))
          .arg(vertices(s->badTriangle, idBase))
          .arg(piece(s->segment[0], s->segment[1], idBase))
          .arg(at)
          .arg(cavityText(*s));
    case Reason::BadAngle: {
      QString angle;
      if (hasTriangle(mesh, s->badTriangle))
        angle =
            tr(", whose smallest angle %1\u00b0 is below %2\u00b0")
                .arg(minAngleDegrees(mesh.point(s->badTriangle[0]), mesh.point(s->badTriangle[1]),
                                     mesh.point(s->badTriangle[2])),
                     0, 'f', 1)
                .arg(minAngle, 0, 'f', 1);
      return tr("Inserted the circumcentre %1 of triangle %2%3%4.")
          .arg(at)
          .arg(vertices(s->badTriangle, idBase))
          .arg(angle)
          .arg(cavityText(*s));
    }
    case Reason::TooLarge:
      return tr("Inserted the circumcentre %1 of triangle %2, larger than the area bound%3.")
          .arg(at)
          .arg(vertices(s->badTriangle, idBase))
          .arg(cavityText(*s));
  }
  return {};
}

}  // namespace fm::ui
