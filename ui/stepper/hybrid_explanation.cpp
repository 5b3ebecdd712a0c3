#include "ui/stepper/hybrid_explanation.h"

#include <QCoreApplication>
#include <QLocale>

#include "ui/stepper/delaunay_explanation.h"

namespace fm::ui {

namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("HybridExplanation", text);
}

// What the phase does, in seed 002's terms.
QString phaseText(HybridMesher::Phase phase) {
  switch (phase) {
    case HybridMesher::Phase::Triangulate:
      return tr(
          "Triangulate the boundary: each boundary node's size s is the mean length of "
          "the two boundary edges that meet there, and the domain is meshed with the "
          "boundary nodes only (constrained Delaunay), its segments blocked so that no "
          "later triangulation can destroy them.");
    case HybridMesher::Phase::Insert:
      return tr(
          "Insert centroids: a new node goes in at the centroid of every triangle too "
          "large for the size function, twice a round, so that at least three nodes lie "
          "between two opposite boundaries; its s is weighted from the triangle's corners "
          "by their distances to it.");
    case HybridMesher::Phase::Smooth:
      return tr(
          "Smooth: a Laplacian filter moves every free node to the mean of its "
          "neighbours and smooths s the same way, the boundary's s held fixed; s is "
          "convected with the nodes and tends to a solution of Laplace's equation "
          "\u2207\u00b2s = 0 on the current mesh.");
    case HybridMesher::Phase::Reconnect:
      return tr(
          "Reconnect: the nodes are reconnected by the Delaunay algorithm (Lawson's edge "
          "flips; the blocked segments are never flipped) to improve the connectivity. "
          "Inserting, smoothing and reconnecting repeat until a round inserts nothing and "
          "the smoothing has settled.");
    case HybridMesher::Phase::Done:
      break;
  }
  return {};
}

}  // namespace

QString hybridPhaseTag(HybridMesher::Phase phase) {
  switch (phase) {
    case HybridMesher::Phase::Triangulate:
      return QStringLiteral("triangulate");
    case HybridMesher::Phase::Insert:
      return QStringLiteral("insert");
    case HybridMesher::Phase::Smooth:
      return QStringLiteral("smooth");
    case HybridMesher::Phase::Reconnect:
      return QStringLiteral("reconnect");
    case HybridMesher::Phase::Done:
      break;
  }
  return {};
}

QString explainHybridStep(const StepEvent& event, const HybridMesher& hybrid, bool started,
                          int idBase) {
  if (!started)
    return tr(
        "Start: the front-Delaunay hybrid (seed 002). Step to triangulate the boundary, "
        "then to insert, smooth and reconnect, round after round.");
  const HybridMesher::Phase phase = hybrid.lastStepPhase();
  const QLocale locale;
  QString what;
  switch (phase) {
    case HybridMesher::Phase::Triangulate:
      what = explainDelaunayStep(event, true, hybrid.mesh(), 0.0, idBase);
      break;
    case HybridMesher::Phase::Insert:
      if (const auto* insertion = std::get_if<InsertionStep>(&event))
        what = tr("Round %1: node %2 at the centroid %3 of a triangle too large for its "
                  "corners' size.")
                   .arg(hybrid.round())
                   .arg(insertion->vertex + idBase)
                   .arg(pointText(insertion->position));
      break;
    case HybridMesher::Phase::Smooth:
      if (const auto* move = std::get_if<VertexMove>(&event))
        what = tr("Round %1, sweep %2: the largest move was node %3's, from %4 to %5.")
                   .arg(hybrid.round())
                   .arg(hybrid.sweep())
                   .arg(move->vertex + idBase)
                   .arg(pointText(move->from), pointText(move->to));
      else
        what = tr("Round %1, sweep %2: no node moved.").arg(hybrid.round()).arg(hybrid.sweep());
      break;
    case HybridMesher::Phase::Reconnect:
      if (const auto* flip = std::get_if<EdgeFlip>(&event))
        what = tr("Round %1: flipped edge %2\u2013%3 to %4\u2013%5.")
                   .arg(hybrid.round())
                   .arg(flip->a + idBase)
                   .arg(flip->b + idBase)
                   .arg(flip->c + idBase)
                   .arg(flip->d + idBase);
      else
        what = tr("Round %1: every edge is locally Delaunay.").arg(hybrid.round());
      break;
    case HybridMesher::Phase::Done:
      break;
  }
  if (hybrid.done() && !std::holds_alternative<OperationError>(event))
    what += QLatin1Char(' ') + tr("Converged after %1 rounds: %2 triangles, %3 nodes.")
                                   .arg(hybrid.report().rounds)
                                   .arg(locale.toString(hybrid.mesh().numTriangles()))
                                   .arg(locale.toString(hybrid.mesh().numPoints()));
  return phaseText(phase) + QStringLiteral("\n\n") + what;
}

}  // namespace fm::ui
