#include "ui/stepper/step_explanation.h"

#include <QCoreApplication>
#include <map>

namespace fm::ui {

namespace {

QString tr(const char* text, const char* disambiguation = nullptr, int n = -1) {
  return QCoreApplication::translate("StepExplanation", text, disambiguation, n);
}

QString num(double v) {
  return QString::number(v, 'g', 4);
}

QString xy(const Vec2& p) {
  return QStringLiteral("(%1, %2)").arg(num(p.x()), num(p.y()));
}

QString candidateName(const Candidate& c) {
  return c.vertex < 0 ? tr("Opt") : tr("node %1").arg(c.vertex);
}

bool survived(const Candidate& c) {
  return c.verdict == Verdict::Accepted || c.verdict == Verdict::LowerScore;
}

bool isRejection(const Candidate& c) {
  return !survived(c) && c.verdict != Verdict::IsBaseVertex;
}

}  // namespace

std::vector<StepPhase> phasesOf(const FrontStep& step) {
  std::vector<StepPhase> phases{StepPhase::SelectEdge, StepPhase::PlaceOpt, StepPhase::Gather,
                                StepPhase::Reject};
  if (step.radii.size() > 1 || step.fallback) phases.push_back(StepPhase::GrowBall);
  phases.insert(phases.end(), {StepPhase::Score, StepPhase::Emit, StepPhase::UpdateFront});
  return phases;
}

QString explainPhase(const FrontStep& s, const TriMesh& mesh, StepPhase phase) {
  const auto [a, b] = s.base;
  const bool known = a >= 0 && b >= 0 && a < mesh.numPoints() && b < mesh.numPoints();
  switch (phase) {
    case StepPhase::SelectEdge: {
      const QString length = known ? num((mesh.point(b) - mesh.point(a)).norm()) : QString("?");
      return tr("Edge %1\u2192%2 (length %3) is the shortest on the front, so it is the base AB.")
          .arg(a)
          .arg(b)
          .arg(length);
    }
    case StepPhase::PlaceOpt: {
      if (!known) return tr("Opt is placed at %1.").arg(xy(s.opt));
      const Vec2 mid = 0.5 * (mesh.point(a) + mesh.point(b));
      return tr("Opt is placed at %1, %2 inside from the middle of AB.")
          .arg(xy(s.opt), num((s.opt - mid).norm()));
    }
    case StepPhase::Gather: {
      if (s.radii.empty()) return tr("This step was not recorded: no candidates are known.");
      int first = 0;
      for (const Candidate& c : s.candidates) first += c.verdict != Verdict::IsBaseVertex;
      return tr("The ball of radius \u03b4 = %1 around Opt gives %n candidate(s) (Opt counted).",
                nullptr, first)
          .arg(num(s.radii.front()));
    }
    case StepPhase::Reject: {
      std::map<Verdict, QStringList> rejected;
      int count = 0;
      for (const Candidate& c : s.candidates)
        if (isRejection(c)) {
          rejected[c.verdict] << candidateName(c);
          ++count;
        }
      if (count == 0) return tr("No candidate is rejected.");
      QStringList parts;
      for (const auto& [verdict, names] : rejected)
        parts << tr("%1: %2").arg(verdictTitle(verdict), names.join(QStringLiteral(", ")));
      return tr("%n rejected \u2014 ", nullptr, count) + parts.join(QStringLiteral("; ")) + ".";
    }
    case StepPhase::GrowBall:
      if (s.fallback)
        return tr(
            "Nothing in the ball was valid even after %n doubling(s): the constrained-"
            "Delaunay fallback picked the visible node with the largest angle.",
            nullptr, static_cast<int>(s.radii.size()) - 1);
      return tr("Nothing valid in the first ball: \u03b4 doubled to %1.")
          .arg(s.radii.empty() ? QString("?") : num(s.radii.back()));
    case StepPhase::Score: {
      int valid = 0;
      for (const Candidate& c : s.candidates) valid += survived(c);
      const QString chosen = s.newVertex ? tr("the new point Opt") : tr("node %1").arg(s.chosen);
      double score = 0.0;
      for (const Candidate& c : s.candidates)
        if (c.verdict == Verdict::Accepted) score = c.score;
      return tr("%n valid candidate(s); the best score is %1 for %2.", nullptr, valid)
          .arg(num(score), chosen);
    }
    case StepPhase::Emit:
      return tr("Triangle %1, %2, %3 is made%4.")
          .arg(s.triangle[0])
          .arg(s.triangle[1])
          .arg(s.triangle[2])
          .arg(s.newVertex ? tr(" with the new vertex %1 at %2").arg(s.chosen).arg(xy(s.apex))
                           : QString());
    case StepPhase::UpdateFront: {
      QStringList removed, added;
      for (const auto& [u, v] : s.removed) removed << QStringLiteral("%1\u2192%2").arg(u).arg(v);
      for (const auto& [u, v] : s.added) added << QStringLiteral("%1\u2192%2").arg(u).arg(v);
      QString text = tr("The front loses %1").arg(removed.join(QStringLiteral(", ")));
      if (!added.isEmpty()) text += tr(" and gains %1").arg(added.join(QStringLiteral(", ")));
      return text + tr("; %n edge(s) are left.", nullptr, static_cast<int>(s.frontSize));
    }
  }
  return {};
}

QString explainStep(const FrontStep& step, const TriMesh& mesh) {
  QStringList sentences;
  for (StepPhase phase : phasesOf(step)) sentences << explainPhase(step, mesh, phase);
  return sentences.join(QLatin1Char(' '));
}

QString stepCaption(const FrontStep& s) {
  int rejected = 0;
  std::map<Verdict, int> why;
  for (const Candidate& c : s.candidates)
    if (isRejection(c)) {
      ++rejected;
      ++why[c.verdict];
    }
  QString text = tr("Step %1: base %2\u2192%3, %4 candidate(s)")
                     .arg(s.step + 1)
                     .arg(s.base.first)
                     .arg(s.base.second)
                     .arg(s.candidates.size());
  if (rejected > 0) {
    QStringList reasons;
    for (const auto& [verdict, n] : why)
      reasons << QStringLiteral("%1 %2").arg(n).arg(verdictTitle(verdict));
    text += tr(", rejected: %1").arg(reasons.join(QStringLiteral(", ")));
  }
  text +=
      s.newVertex ? tr(" \u2192 new vertex %1").arg(s.chosen) : tr(" \u2192 node %1").arg(s.chosen);
  if (s.fallback) text += tr(" (fallback)");
  return text;
}

}  // namespace fm::ui
