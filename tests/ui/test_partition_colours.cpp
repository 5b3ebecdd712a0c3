// Colour by partition: a divide-and-conquer mesh made from the Mesher dock keeps its cut tree in
// the document; every node's triangles take one colour, nodes that meet (across a triangle edge,
// or leaves whose boxes touch) take different ones, merges never look like leaves, the legend
// counts what was drawn, and the cut lines follow the mesh through undo.
#include <QAction>
#include <QComboBox>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <QUndoStack>
#include <map>
#include <set>

#include "core/mesh/verify_topology.h"
#include "ui/document/document.h"
#include "ui/document/mesh_job.h"
#include "ui/layers/mesh_layer.h"
#include "ui/layers/partition_layer.h"
#include "ui/main_window.h"
#include "ui/panels/mesher_panel.h"
#include "ui/style/partition_colours.h"

using namespace fm;
using namespace fm::ui;

class TestPartitionColours : public QObject {
  Q_OBJECT

 private:
  MainWindow* window_ = nullptr;

  void meshFromTheDock(Algorithm algorithm, double leafTriangles) {
    QVERIFY(window_->openFile(FRONTMESH_SAMPLES "/plate_with_holes.poly"));
    MeshOptions options = window_->document().options();
    options.algorithm = algorithm;
    options.partition.leafTriangles = leafTriangles;
    window_->document().setOptions(options);
    MesherPanel& mesher = window_->mesherPanel();
    QSignalSpy finished(&mesher.job(), &MeshJob::finished);
    mesher.startMeshing();
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 60000);
    QVERIFY(window_->document().hasMesh());
    const TopologyReport report =
        verifyTopology(*window_->document().mesh(), window_->document().domain());
    QVERIFY2(report.ok(), report.summary().c_str());
  }

  void colourBy(MeshLayer::Colouring colouring) {
    auto* box = window_->findChild<QComboBox*>("colouringBox");
    QVERIFY(box);
    box->setCurrentIndex(box->findData(static_cast<int>(colouring)));
    QCOMPARE(window_->meshLayer().colouring(), colouring);
  }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    window_ = new MainWindow(false);
    window_->setInteractive(false);
    window_->resize(1400, 900);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
  }

  void cleanupTestCase() { delete window_; }

  void divideAndConquerColoursEachPartition() {
    meshFromTheDock(Algorithm::DivideAndConquer, 150);
    const Document& doc = window_->document();
    QVERIFY(doc.partition());
    const PartitionTree& tree = *doc.partition();
    QVERIFY2(tree.leafCount() >= 16, "a small leaf size cuts the plate many times");
    colourBy(MeshLayer::Colouring::Partition);
    const MeshLayer& layer = window_->meshLayer();
    const TriMesh& mesh = *doc.mesh();
    QCOMPARE(layer.mesh(), &mesh);
    QCOMPARE(mesh.tags.size(), mesh.triangles.size());

    // One colour per node, on every one of its triangles.
    std::map<int, QRgb> colourOf;
    std::set<QRgb> distinct;
    for (int t = 0; t < mesh.numTriangles(); ++t) {
      const QColor c = layer.triangleColour(t);
      QVERIFY(c.isValid());
      const int tag = mesh.tags[static_cast<size_t>(t)];
      QVERIFY(tag >= 1 && tag <= tree.size());
      const auto [it, added] = colourOf.emplace(tag, c.rgb());
      if (!added) QCOMPARE(c.rgb(), it->second);
      distinct.insert(c.rgb());
    }
    std::set<int> madeTriangles(mesh.tags.begin(), mesh.tags.end());
    QCOMPARE(colourOf.size(), madeTriangles.size());
    // The distinct colours are the palette entries those nodes were given, no more, no less.
    const PartitionPalette& palette = layer.partitionPalette();
    std::set<int> entries;
    for (int tag : madeTriangles) entries.insert(palette.indexOfTag(tag));
    QCOMPARE(distinct.size(), entries.size());
    QVERIFY(distinct.size() >= 6);

    // Nodes that share a triangle edge differ.
    int crossings = 0;
    for (int t = 0; t < mesh.numTriangles(); ++t)
      for (int e = 0; e < 3; ++e) {
        const int u = mesh.neighbours[static_cast<size_t>(t)][static_cast<size_t>(e)];
        if (u < 0 || mesh.tags[static_cast<size_t>(u)] == mesh.tags[static_cast<size_t>(t)])
          continue;
        ++crossings;
        QVERIFY2(colourOf[mesh.tags[static_cast<size_t>(u)]] !=
                     colourOf[mesh.tags[static_cast<size_t>(t)]],
                 qPrintable(QString("triangles %1 and %2").arg(t).arg(u)));
      }
    QVERIFY(crossings > 0);
    // Leaves whose boxes touch differ; a leaf never takes a merge's colour.
    std::set<QRgb> leafColours, mergeColours;
    const double tolerance = 1e-9 * tree.root().box.diagonal();
    int touching = 0;
    for (int a : madeTriangles) {
      const PartitionNode& na = tree.node(a);
      (na.leaf() ? leafColours : mergeColours).insert(colourOf[a]);
      if (!na.leaf()) continue;
      for (int b : madeTriangles) {
        const PartitionNode& nb = tree.node(b);
        if (b <= a || !nb.leaf() || !leafBoxesTouch(na.box, nb.box, tolerance)) continue;
        ++touching;
        QVERIFY2(colourOf[a] != colourOf[b], qPrintable(QString("leaves %1 and %2").arg(a).arg(b)));
      }
    }
    QVERIFY(touching >= tree.leafCount());
    for (QRgb c : leafColours) QVERIFY(!mergeColours.count(c));

    // The legend counts the nodes drawn: leaves, then merges by depth from the root.
    int leaves = 0, merges = 0;
    for (int tag : madeTriangles) ++(tree.node(tag).leaf() ? leaves : merges);
    QVERIFY(layer.legend().isVisible());
    const auto& rows = layer.legend().rows();
    QVERIFY(rows.size() >= 2);
    QCOMPARE(rows[0].text, QString("Leaves: %1").arg(leaves));
    QCOMPARE(rows[1].text, QString("Merge, root: 1"));
    int mergesListed = 0;
    for (size_t i = 1; i < rows.size(); ++i) mergesListed += rows[i].text.section(": ", -1).toInt();
    QCOMPARE(mergesListed, merges);

    // The cut lines: one per inner node, toggled from the Display dock, gone with the mesh.
    int inner = 0;
    for (const PartitionNode& node : tree.nodes) inner += node.leaf() ? 0 : 1;
    QAction* cuts = window_->action("actionShowPartitionCuts");
    QVERIFY(cuts->isEnabled());
    QCOMPARE(window_->partitionLayer().cutCount(), inner);
    QVERIFY(window_->partitionLayer().isVisible());
    cuts->setChecked(false);
    QVERIFY(!window_->partitionLayer().isVisible());
    cuts->setChecked(true);
    window_->document().undoStack()->undo();
    QVERIFY(!window_->document().partition());
    QVERIFY(!cuts->isEnabled());
    QCOMPARE(window_->partitionLayer().cutCount(), 0);
    window_->document().undoStack()->redo();
    QCOMPARE(window_->document().partition().get(), &tree);
    QCOMPARE(window_->partitionLayer().cutCount(), inner);
    window_->viewImage();  // draws with the legend and the cut lines
  }

  void advancingFrontHasNoCutTree() {
    meshFromTheDock(Algorithm::AdvancingFront, PartitionOptions{}.leafTriangles);
    QVERIFY(!window_->document().partition());
    QVERIFY(!window_->action("actionShowPartitionCuts")->isEnabled());
    QCOMPARE(window_->partitionLayer().cutCount(), 0);
    colourBy(MeshLayer::Colouring::Partition);
    const TriMesh& mesh = *window_->document().mesh();
    std::set<int> tags(mesh.tags.begin(), mesh.tags.end());
    std::set<QRgb> distinct;
    for (int t = 0; t < mesh.numTriangles(); ++t)
      distinct.insert(window_->meshLayer().triangleColour(t).rgb());
    QCOMPARE(distinct.size(), tags.size());
    QCOMPARE(window_->meshLayer().legend().rows().front().text,
             QString("%1 tag(s)").arg(tags.size()));
  }
};

QTEST_MAIN(TestPartitionColours)
#include "test_partition_colours.moc"
