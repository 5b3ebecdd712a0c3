#pragma once

#include <QCoreApplication>
#include <QString>
#include <optional>
#include <vector>

#include "core/pipeline/mesh_options.h"

namespace fm::ui {

// What one side of the compare view meshes with: an algorithm, or the advancing front with its
// minimum-angle guarantee (--min-angle), and the few options a comparison varies.
enum class CompareChoice {
  AdvancingFront,
  FrontMinAngle,
  DivideAndConquer,
  ConstrainedDelaunay,
  Ruppert,
  Hybrid
};

struct CompareChoiceText {
  Q_DECLARE_TR_FUNCTIONS(CompareChoiceText)
};

// In the order to list them.
const std::vector<CompareChoice>& allCompareChoices();
// "af", "af-min-angle", "dc", "cdt", "ruppert", "hybrid": the names --compare takes.
QString compareChoiceName(CompareChoice choice);
std::optional<CompareChoice> parseCompareChoice(const QString& name);
// The names, comma-separated, for a usage message.
QString compareChoiceNames();
// "Advancing front", "Ruppert refinement"...
QString compareChoiceTitle(CompareChoice choice);

// The front meshers fill the domain to a size field (automatic or a uniform h); the Delaunay
// meshers and the hybrid take their points from the boundary.
bool choiceTakesSize(CompareChoice choice);
// Ruppert's bound, and the front's guaranteed one.
bool choiceTakesMinAngle(CompareChoice choice);

struct CompareSideOptions {
  CompareChoice choice = CompareChoice::AdvancingFront;
  bool automaticSize = true;
  double h = 0.0;          // the uniform size when not automatic
  double minAngle = 30.0;  // degrees, for the choices that take one
};

// The document's options (its cleanup, boundary and partition settings) with the side's
// algorithm, size and angle bound.
MeshOptions meshOptionsFor(const CompareSideOptions& side, const MeshOptions& base);

// A short name for the legend and the table: "Advancing front", "Ruppert 30°",
// "Advancing front ≥ 30°".
QString compareSideLabel(const CompareSideOptions& side);

// A side as the command line gives it: NAME or NAME@DEGREES (the minimum angle, for ruppert and
// af-min-angle). Empty with *error set when it is not one.
std::optional<CompareSideOptions> parseCompareSide(const QString& text, QString* error);

}  // namespace fm::ui
