#pragma once

#include <QString>

#include "core/hybrid/hybrid_mesher.h"
#include "core/operation/step_event.h"

namespace fm::ui {

// The Teaching dock's tag of a hybrid phase in hybrid.txt: "triangulate", "insert", "smooth",
// "reconnect" ("" for Done).
QString hybridPhaseTag(HybridMesher::Phase phase);

// One front-Delaunay hybrid step in plain words: what its phase does, as seed 002 describes it,
// then what this step did ("Round 3, centroid of (7, 9, 30), ..."). The triangulation's own steps
// are told as the Delaunay mesher's are; `started` tells a step from the start.
QString explainHybridStep(const StepEvent& event, const HybridMesher& hybrid, bool started,
                          int idBase);

}  // namespace fm::ui
