#include "ui/compare/compare_choice.h"

#include <QStringList>

#include "core/delaunay/delaunay_options.h"

namespace fm::ui {

const std::vector<CompareChoice>& allCompareChoices() {
  static const std::vector<CompareChoice> all{
      CompareChoice::AdvancingFront,   CompareChoice::FrontMinAngle,
      CompareChoice::DivideAndConquer, CompareChoice::ConstrainedDelaunay,
      CompareChoice::Ruppert,          CompareChoice::Hybrid};
  return all;
}

QString compareChoiceName(CompareChoice choice) {
  switch (choice) {
    case CompareChoice::AdvancingFront:
      return QStringLiteral("af");
    case CompareChoice::FrontMinAngle:
      return QStringLiteral("af-min-angle");
    case CompareChoice::DivideAndConquer:
      return QStringLiteral("dc");
    case CompareChoice::ConstrainedDelaunay:
      return QStringLiteral("cdt");
    case CompareChoice::Ruppert:
      return QStringLiteral("ruppert");
    case CompareChoice::Hybrid:
      return QStringLiteral("hybrid");
  }
  return {};
}

std::optional<CompareChoice> parseCompareChoice(const QString& name) {
  for (CompareChoice c : allCompareChoices())
    if (compareChoiceName(c) == name) return c;
  return std::nullopt;
}

QString compareChoiceNames() {
  QStringList names;
  for (CompareChoice c : allCompareChoices()) names << compareChoiceName(c);
  return names.join(QStringLiteral(", "));
}

QString compareChoiceTitle(CompareChoice choice) {
  switch (choice) {
    case CompareChoice::AdvancingFront:
      return CompareChoiceText::tr("Advancing front");
    case CompareChoice::FrontMinAngle:
      return CompareChoiceText::tr("Advancing front, min angle");
    case CompareChoice::DivideAndConquer:
      return CompareChoiceText::tr("Divide and conquer");
    case CompareChoice::ConstrainedDelaunay:
      return CompareChoiceText::tr("Constrained Delaunay");
    case CompareChoice::Ruppert:
      return CompareChoiceText::tr("Ruppert refinement");
    case CompareChoice::Hybrid:
      return CompareChoiceText::tr("Front-Delaunay hybrid");
  }
  return {};
}

bool choiceTakesSize(CompareChoice choice) {
  return choice == CompareChoice::AdvancingFront || choice == CompareChoice::FrontMinAngle ||
         choice == CompareChoice::DivideAndConquer;
}

bool choiceTakesMinAngle(CompareChoice choice) {
  return choice == CompareChoice::FrontMinAngle || choice == CompareChoice::Ruppert;
}

MeshOptions meshOptionsFor(const CompareSideOptions& side, const MeshOptions& base) {
  MeshOptions options = base;
  options.minAngleGuarantee = false;
  switch (side.choice) {
    case CompareChoice::AdvancingFront:
      options.algorithm = Algorithm::AdvancingFront;
      break;
    case CompareChoice::FrontMinAngle:
      options.algorithm = Algorithm::AdvancingFront;
      options.minAngleGuarantee = true;
      break;
    case CompareChoice::DivideAndConquer:
      options.algorithm = Algorithm::DivideAndConquer;
      break;
    case CompareChoice::ConstrainedDelaunay:
      options.algorithm = Algorithm::ConstrainedDelaunay;
      break;
    case CompareChoice::Ruppert:
      options.algorithm = Algorithm::Ruppert;
      break;
    case CompareChoice::Hybrid:
      options.algorithm = Algorithm::Hybrid;
      break;
  }
  if (choiceTakesSize(side.choice)) {
    options.size.automatic = side.automaticSize;
    if (!side.automaticSize) options.size.h = side.h;
  }
  if (choiceTakesMinAngle(side.choice)) options.delaunay.minAngle = side.minAngle;
  return options;
}

QString compareSideLabel(const CompareSideOptions& side) {
  const QString degrees = QString::number(side.minAngle, 'g', 3) + QStringLiteral("\u00b0");
  switch (side.choice) {
    case CompareChoice::FrontMinAngle:
      return CompareChoiceText::tr("Advancing front \u2265 %1").arg(degrees);
    case CompareChoice::Ruppert:
      return CompareChoiceText::tr("Ruppert %1").arg(degrees);
    default:
      return compareChoiceTitle(side.choice);
  }
}

std::optional<CompareSideOptions> parseCompareSide(const QString& text, QString* error) {
  const QStringList parts = text.trimmed().split(QLatin1Char('@'));
  const std::optional<CompareChoice> choice = parseCompareChoice(parts.front());
  if (!choice || parts.size() > 2) {
    *error = CompareChoiceText::tr("'%1' is not a mesher to compare; the choices are %2")
                 .arg(text, compareChoiceNames());
    return std::nullopt;
  }
  CompareSideOptions side;
  side.choice = *choice;
  if (parts.size() == 2) {
    bool ok = false;
    const double degrees = parts[1].toDouble(&ok);
    if (!choiceTakesMinAngle(*choice)) {
      *error = CompareChoiceText::tr("'%1': only ruppert and af-min-angle take @DEGREES").arg(text);
      return std::nullopt;
    }
    if (!ok || !(degrees >= 0.0 && degrees < kMaxRefinementAngle)) {
      *error = CompareChoiceText::tr(
                   "'%1': the minimum angle must be a number of degrees from "
                   "0 to below %2")
                   .arg(text)
                   .arg(kMaxRefinementAngle);
      return std::nullopt;
    }
    side.minAngle = degrees;
  }
  return side;
}

}  // namespace fm::ui
