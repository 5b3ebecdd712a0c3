#include "ui/stepper/partition_explanation.h"

#include <QLocale>
#include <QObject>

namespace fm::ui {

namespace {

QString number(double value) {
  return QLocale().toString(value, 'g', 3);
}

QString count(int value) {
  return QLocale().toString(value);
}

}  // namespace

int cutNumber(const PartitionTree& tree, int node) {
  if (node < 1 || node > tree.size() || tree.node(node).leaf()) return 0;
  int k = 0;
  for (int id = 1; id <= node; ++id) k += tree.node(id).leaf() ? 0 : 1;
  return k;
}

QString explainPartitionEvent(const PartitionEvent& event, const PartitionTree& tree) {
  if (event.node < 1 || event.node > tree.size()) return {};
  const PartitionNode& node = tree.node(event.node);
  const int edges = static_cast<int>(event.front.size());
  switch (event.kind) {
    case PartitionEvent::Kind::Cut:
      return QObject::tr(
                 "Cut %1: %2 = %3 splits node %4 into %5 and %6, an empty zone of %7 "
                 "on each side")
          .arg(cutNumber(tree, event.node))
          .arg(event.axis == 0 ? QStringLiteral("x") : QStringLiteral("y"))
          .arg(number(event.position))
          .arg(event.node)
          .arg(node.children[0])
          .arg(node.children[1])
          .arg(number(event.zoneWidth));
    case PartitionEvent::Kind::LeafStart:
      if (event.seeded)
        return QObject::tr(
                   "Leaf %1 starts: no front in its box, so it grows out from one seed "
                   "triangle")
            .arg(event.node);
      if (edges == 0)
        return QObject::tr("Leaf %1 starts: nothing of the domain in its box").arg(event.node);
      return QObject::tr("Leaf %1 starts: %2 front edges in its box, meshed up to its walls")
          .arg(event.node)
          .arg(count(edges));
    case PartitionEvent::Kind::LeafEnd:
      return QObject::tr("Leaf %1: %2 triangles, %3 edges exposed at its walls")
          .arg(event.node)
          .arg(count(event.trianglesMade))
          .arg(count(edges));
    case PartitionEvent::Kind::MergeStart:
      return QObject::tr(
                 "Merge %1 starts: the front restarts from the %2 edges that %3 and %4 "
                 "exposed")
          .arg(event.node)
          .arg(count(edges))
          .arg(node.children[0])
          .arg(node.children[1]);
    case PartitionEvent::Kind::MergeEnd:
      if (!node.walled)
        return QObject::tr("Merge %1: %2 triangles closing the mesh between %3 and %4")
            .arg(event.node)
            .arg(count(event.trianglesMade))
            .arg(node.children[0])
            .arg(node.children[1]);
      return QObject::tr(
                 "Merge %1: %2 triangles closing the wall between %3 and %4, %5 edges "
                 "exposed")
          .arg(event.node)
          .arg(count(event.trianglesMade))
          .arg(node.children[0])
          .arg(node.children[1])
          .arg(count(edges));
  }
  return {};
}

}  // namespace fm::ui
