// The document model, its undoable commands and the boundary edits, without widgets.
#include <QSignalSpy>
#include <QTest>

#include "ui/document/document.h"
#include "ui/document/document_commands.h"
#include "ui/editor/domain_edits.h"
#include "ui/editor/domain_pick.h"

using namespace fm;
using namespace fm::ui;

Q_DECLARE_METATYPE(std::vector<fm::Vec2>)

namespace {

Domain unitSquare() {
  Domain d;
  d.addLoop({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 1);
  return d;
}

std::vector<DrawnPoint> drawn(const std::vector<Vec2>& points) {
  std::vector<DrawnPoint> out;
  for (const Vec2& p : points) out.push_back({p, -1});
  return out;
}

}  // namespace

class TestDocumentCommands : public QObject {
  Q_OBJECT

 private slots:
  void editUndoRedo() {
    Document doc;
    QSignalSpy changed(&doc, &Document::domainChanged);
    doc.undoStack()->push(new EditDomainCommand(doc, "square", unitSquare()));
    QCOMPARE(doc.domain().vertices.size(), size_t(4));
    QVERIFY(doc.isModified());
    doc.undoStack()->undo();
    QVERIFY(doc.domain().empty());
    QVERIFY(!doc.isModified());
    doc.undoStack()->redo();
    QCOMPARE(doc.domain().segments.size(), size_t(4));
    QCOMPARE(changed.count(), 3);
  }

  void dragMergesIntoOneStep() {
    Document doc;
    doc.reset(unitSquare(), nullptr, {}, {});
    const int drag = nextDragId();
    for (int i = 1; i <= 5; ++i)
      doc.undoStack()->push(
          new MovePointsCommand(doc, {2}, {}, {Vec2(1, 1)}, {Vec2(1 + 0.1 * i, 1)}, drag));
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.domain().point(2), Vec2(1.5, 1));
    // A second drag of the same vertex is its own step.
    doc.undoStack()->push(
        new MovePointsCommand(doc, {2}, {}, {Vec2(1.5, 1)}, {Vec2(2, 2)}, nextDragId()));
    QCOMPARE(doc.undoStack()->count(), 2);
    doc.undoStack()->undo();
    QCOMPARE(doc.domain().point(2), Vec2(1.5, 1));
    doc.undoStack()->undo();
    QCOMPARE(doc.domain().point(2), Vec2(1, 1));
  }

  void moveEmitsOnlyMovedVertices() {
    Document doc;
    doc.reset(unitSquare(), nullptr, {}, {});
    QSignalSpy moved(&doc, &Document::verticesMoved);
    QSignalSpy structural(&doc, &Document::domainChanged);
    doc.undoStack()->push(new MovePointsCommand(doc, {0, 3}, {}, {Vec2(0, 0), Vec2(0, 1)},
                                                {Vec2(-1, 0), Vec2(-1, 1)}, nextDragId()));
    QCOMPARE(moved.count(), 1);
    QCOMPARE(moved.first().first().value<QVector<int>>(), (QVector<int>{0, 3}));
    QCOMPARE(structural.count(), 0);
  }

  void targetSizeUndo() {
    Document doc;
    doc.reset(unitSquare(), nullptr, {}, {});
    doc.undoStack()->push(new SetTargetSizeCommand(doc, {0, 1}, 0.25));
    QCOMPARE(doc.domain().vertices[0].targetSize, 0.25);
    QCOMPARE(doc.domain().vertices[1].targetSize, 0.25);
    QCOMPARE(doc.domain().vertices[2].targetSize, 0.0);
    doc.undoStack()->undo();
    QCOMPARE(doc.domain().vertices[0].targetSize, 0.0);
  }

  void meshGoesStaleAndBack() {
    Document doc;
    doc.reset(unitSquare(), nullptr, {}, {});
    auto mesh = std::make_shared<TriMesh>();
    for (const auto& v : doc.domain().vertices) mesh->addPoint(v.position);
    mesh->addTriangle(0, 1, 2);
    mesh->addTriangle(0, 2, 3);
    doc.undoStack()->push(new SetMeshCommand(doc, "mesh", mesh, nullptr));
    QVERIFY(doc.hasMesh());
    QVERIFY(!doc.meshIsStale());
    QSignalSpy stale(&doc, &Document::meshStaleChanged);
    doc.undoStack()->push(
        new MovePointsCommand(doc, {2}, {}, {Vec2(1, 1)}, {Vec2(2, 2)}, nextDragId()));
    QVERIFY(doc.meshIsStale());
    doc.undoStack()->undo();
    QVERIFY(!doc.meshIsStale());
    QCOMPARE(stale.count(), 2);
    doc.undoStack()->undo();
    QVERIFY(!doc.hasMesh());
  }

  void optionsMarkModified() {
    Document doc;
    QSignalSpy modified(&doc, &Document::modifiedChanged);
    MeshOptions options;
    options.size.automatic = false;
    options.size.h = 0.1;
    doc.setOptions(options);
    QVERIFY(doc.isModified());
    doc.markSaved("/tmp/x.fmproj");
    QVERIFY(!doc.isModified());
    QCOMPARE(modified.count(), 2);
    QCOMPARE(doc.displayName(), QString("x.fmproj"));
  }

  void outerLoopIsCounterClockwise() {
    const Domain d =
        withChain({}, drawn({{0, 0}, {0, 1}, {1, 1}, {1, 0}}), ChainKind::OuterLoop, 1);
    std::vector<Vec2> polygon;
    for (const auto& v : d.vertices) polygon.push_back(v.position);
    // Drawn clockwise, stored counter-clockwise.
    QVERIFY(polygonSignedArea(polygon) > 0);
    QCOMPARE(d.segments.size(), size_t(4));
    for (const Segment& s : d.segments) QCOMPARE(s.marker, 1);
    QVERIFY(d.holes.empty());
  }

  void holeLoopGetsAnInsidePoint_data() {
    QTest::addColumn<std::vector<Vec2>>("points");
    QTest::newRow("square") << std::vector<Vec2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    QTest::newRow("L-shape") << std::vector<Vec2>{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
    QTest::newRow("C-shape") << std::vector<Vec2>{{0, 0}, {3, 0}, {3, 1}, {1, 1},
                                                  {1, 2}, {3, 2}, {3, 3}, {0, 3}};
    QTest::newRow("thin triangle") << std::vector<Vec2>{{0, 0}, {10, 0}, {10, 0.1}};
  }
  void holeLoopGetsAnInsidePoint() {
    QFETCH(std::vector<Vec2>, points);
    const Domain d = withChain(unitSquare(), drawn(points), ChainKind::HoleLoop, 2);
    QCOMPARE(d.holes.size(), size_t(1));
    std::vector<Vec2> polygon(points);
    QVERIFY(insidePolygon(polygon, d.holes[0]));
    std::vector<Vec2> stored;
    for (size_t v = 4; v < d.vertices.size(); ++v) stored.push_back(d.vertices[v].position);
    QVERIFY(polygonSignedArea(stored) < 0);
  }

  void constraintReusesVertices() {
    // A chain from a corner of the square to a new point inside.
    const Domain d =
        withChain(unitSquare(), {{Vec2(0, 0), 0}, {Vec2(0.5, 0.5), -1}}, ChainKind::Constraint, 3);
    QCOMPARE(d.vertices.size(), size_t(5));
    QCOMPARE(d.segments.size(), size_t(5));
    QCOMPARE(d.segments.back().a, 0);
    QCOMPARE(d.segments.back().b, 4);
  }

  void tooShortChainsAddNothing() {
    QCOMPARE(withChain({}, drawn({{0, 0}, {1, 0}}), ChainKind::OuterLoop).segments.size(),
             size_t(0));
    QCOMPARE(withChain({}, drawn({{0, 0}, {0, 0}}), ChainKind::Constraint).segments.size(),
             size_t(0));
  }

  void insertVertexSplitsSegment() {
    const Domain d = withVertexOnSegment(unitSquare(), 0, Vec2(0.3, 0.2));
    QCOMPARE(d.vertices.size(), size_t(5));
    QCOMPARE(d.segments.size(), size_t(5));
    QCOMPARE(d.vertices[4].position, Vec2(0.3, 0.0));  // projected onto the segment
    QCOMPARE(d.segments[0].b, 4);
    QCOMPARE(d.segments[4].a, 4);
    QCOMPARE(d.segments[4].b, 1);
    QCOMPARE(d.segments[4].marker, 1);
  }

  void deleteVertexBridgesLoop() {
    Domain pentagon;
    pentagon.addLoop({{0, 0}, {2, 0}, {2, 1}, {1, 2}, {0, 1}});
    const Domain d = withoutItems(pentagon, {3}, {}, {});
    QCOMPARE(d.vertices.size(), size_t(4));
    QCOMPARE(d.segments.size(), size_t(4));
    // Still one closed loop: every vertex has two segments.
    std::vector<int> degree(4, 0);
    for (const Segment& s : d.segments) {
      ++degree[static_cast<size_t>(s.a)];
      ++degree[static_cast<size_t>(s.b)];
    }
    for (int k : degree) QCOMPARE(k, 2);
  }

  void deleteSegmentOpensLoop() {
    const Domain d = withoutItems(unitSquare(), {}, {1}, {});
    QCOMPARE(d.vertices.size(), size_t(4));
    QCOMPARE(d.segments.size(), size_t(3));
  }

  void deleteLoopTakesItsHole() {
    Domain d = unitSquare();
    d = withChain(d, drawn({{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}}),
                  ChainKind::HoleLoop);
    d.holes.push_back(Vec2(0.1, 0.1));  // not inside the hole loop: stays
    const Domain after = withoutChains(d, {5}, {});
    QCOMPARE(after.vertices.size(), size_t(4));
    QCOMPARE(after.segments.size(), size_t(4));
    QCOMPARE(after.holes.size(), size_t(1));
    QCOMPARE(after.holes[0], Vec2(0.1, 0.1));
  }

  void resampleTouchedLoopOnly() {
    Domain d = unitSquare();
    d = withChain(d, drawn({{2, 0}, {3, 0}, {3, 1}, {2, 1}}), ChainKind::OuterLoop);
    const Domain after = withResampledChains(d, {}, {5}, 0.25, 20.0);
    // The second square gets 4 vertices per side, the first keeps its 4.
    QCOMPARE(after.vertices.size(), size_t(4 + 16));
    QCOMPARE(after.segments.size(), size_t(4 + 16));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, withResampledChains(d, {0}, {}, -1.0, 20.0));
  }

  void pickWithinTolerance() {
    const Domain d = unitSquare();
    DomainPick hit = pickDomain(d, Vec2(1.02, 0.99), 0.05);
    QCOMPARE(hit.kind, DomainPick::Kind::Vertex);
    QCOMPARE(hit.id, 2);
    hit = pickDomain(d, Vec2(0.5, 0.03), 0.05);
    QCOMPARE(hit.kind, DomainPick::Kind::Segment);
    QCOMPARE(hit.id, 0);
    QCOMPARE(hit.point, Vec2(0.5, 0.0));
    QVERIFY(!pickDomain(d, Vec2(0.5, 0.5), 0.05));
  }
};

QTEST_GUILESS_MAIN(TestDocumentCommands)
#include "test_document_commands.moc"
