#pragma once

#include <QString>

#include "core/mesh/tri_mesh.h"
#include "core/operation/step_event.h"

namespace fm::ui {

// One constrained Delaunay or Ruppert step in plain words, with its numbers and why the point
// went in: "Input vertex 12 at (0.5, 0.25): its cavity of 4 triangles became a fan of 6", "Split
// segment piece 3-41, which a vertex encroached", "Inserted the circumcentre of (7, 9, 30),
// whose smallest angle 14.2 deg is below 30 deg". Vertex numbers are the input file's (idBase);
// `started` tells the carving step (monostate) from the start.
QString explainDelaunayStep(const StepEvent& event, bool started, const TriMesh& mesh,
                            double minAngle, int idBase);

// "(x, y)" with six significant digits, as the step texts show points.
QString pointText(const Vec2& p);

}  // namespace fm::ui
