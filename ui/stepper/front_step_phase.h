#pragma once

#include <QColor>
#include <QString>

#include "core/operation/step_event.h"

// The phases of one advancing-front step as the teaching panel walks through them, and the
// colours every view and legend uses for the candidates' verdicts.
namespace fm::ui {

enum class StepPhase {
  SelectEdge,   // take the shortest front edge AB
  PlaceOpt,     // put Opt on AB's inward normal at the local size
  Gather,       // collect the front nodes in the ball of radius delta around Opt
  Reject,       // throw out the candidates that would make an invalid triangle
  GrowBall,     // nothing valid: double delta and gather again
  Score,        // rank the survivors by quality
  Emit,         // make the triangle ABC
  UpdateFront,  // remove AB, and add or cancel AC and CB
};
inline constexpr int kStepPhaseCount = 8;

// One more than the last Verdict: the size of per-verdict tables.
inline constexpr int kVerdictCount = static_cast<int>(Verdict::OutsideWall) + 1;

QColor verdictColour(Verdict verdict);
QString verdictTitle(Verdict verdict);

namespace step_colours {
inline const QColor kFront{0x2b, 0x5f, 0x9e};
inline const QColor kQueueHead{0x00, 0xa6, 0xd6};
inline const QColor kBase{0x11, 0x11, 0x11};
inline const QColor kOpt{0xe0, 0x1e, 0x9b};
inline const QColor kBall{0x9a, 0x6a, 0xc8};
inline const QColor kNewTriangle{0x7f, 0xd3, 0x6b};
inline const QColor kRemoved{0xd6, 0x27, 0x28};
inline const QColor kAdded{0x1a, 0x9e, 0x3a};
inline const QColor kProblem{0xff, 0x00, 0x00};
inline const QColor kCrossing{0x11, 0x11, 0x11};
inline const QColor kSelected{0xff, 0x8c, 0x00};
}  // namespace step_colours

}  // namespace fm::ui
