#pragma once

#include <QString>
#include <QStringList>

#include "core/mesh/tri_mesh.h"
#include "core/operation/step_event.h"
#include "ui/stepper/front_step_phase.h"

namespace fm::ui {

// The phases a step went through (it grows the ball only when the first one had nothing valid).
std::vector<StepPhase> phasesOf(const FrontStep& step);

// One phase of a step in plain words, with the step's own numbers.
QString explainPhase(const FrontStep& step, const TriMesh& mesh, StepPhase phase);

// The whole step in plain words: a short paragraph, one sentence per phase it went through.
QString explainStep(const FrontStep& step, const TriMesh& mesh);

// One line for captions: "Step 20: edge 12->57, 3 candidates, 1 rejected (crosses the front)...".
QString stepCaption(const FrontStep& step);

}  // namespace fm::ui
