#include "ui/stepper/front_step_phase.h"

#include <QCoreApplication>

namespace fm::ui {

QColor verdictColour(Verdict verdict) {
  switch (verdict) {
    case Verdict::Accepted:
      return {0x1a, 0x9e, 0x3a};
    case Verdict::CrossesFront:
      return {0xd6, 0x27, 0x28};
    case Verdict::Inverted:
      return {0x8c, 0x56, 0x4b};
    case Verdict::ContainsNode:
      return {0x94, 0x67, 0xbd};
    case Verdict::TooCloseToFront:
      return {0xff, 0x7f, 0x0e};
    case Verdict::TooCloseToNode:
      return {0xc9, 0xa2, 0x00};
    case Verdict::LowerScore:
      return {0x1f, 0x77, 0xb4};
    case Verdict::IsBaseVertex:
      return {0x9a, 0x9a, 0x9a};
    case Verdict::OutsideWall:
      return {0x17, 0xbe, 0xcf};
  }
  return Qt::black;
}

QString verdictTitle(Verdict verdict) {
  const char* context = "Verdict";
  switch (verdict) {
    case Verdict::Accepted:
      return QCoreApplication::translate(context, "accepted");
    case Verdict::CrossesFront:
      return QCoreApplication::translate(context, "crosses the front");
    case Verdict::Inverted:
      return QCoreApplication::translate(context, "inverted (not left of AB)");
    case Verdict::ContainsNode:
      return QCoreApplication::translate(context, "contains a node");
    case Verdict::TooCloseToFront:
      return QCoreApplication::translate(context, "too close to the front");
    case Verdict::TooCloseToNode:
      return QCoreApplication::translate(context, "too close to a node");
    case Verdict::LowerScore:
      return QCoreApplication::translate(context, "valid, lower score");
    case Verdict::IsBaseVertex:
      return QCoreApplication::translate(context, "is A or B");
    case Verdict::OutsideWall:
      return QCoreApplication::translate(context, "outside the partition wall");
  }
  return {};
}

}  // namespace fm::ui
