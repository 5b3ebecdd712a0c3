#include <QTest>

#include "core/domain/validate.h"
#include "core/mesh/verify_topology.h"
#include "core/pipeline/mesh_pipeline.h"
#include "support/random_domains.h"

using namespace fm;

// The robustness set: seeded random polygons (spiky stars, holes, interior constraints, narrow
// slits, isolated vertices) must all mesh to conforming meshes, raw and cleaned, as
// verifyTopology checks them (the cleanup keeps isolated vertices where they are).
class TestFrontRandom : public QObject {
  Q_OBJECT

 private slots:
  void randomPolygonsMesh_data() {
    QTest::addColumn<int>("index");
    for (int i = 0; i < 250; ++i) QTest::newRow(qPrintable(QString("domain %1").arg(i))) << i;
  }
  void randomPolygonsMesh() {
    QFETCH(int, index);
    static const std::vector<testing::RandomDomain> domains = testing::randomDomainSet(250);
    const testing::RandomDomain& random = domains[static_cast<size_t>(index)];
    const Domain& domain = random.domain;
    QVERIFY2(!hasErrors(validate(domain)), random.description.c_str());
    for (bool cleanup : {false, true}) {
      MeshOptions options;
      options.cleanup = cleanup;
      const MeshResult result = meshDomain(domain, options);
      QVERIFY2(result.ok(), qPrintable(QString::fromStdString(random.description) + ": " +
                                       (result.error ? result.error->message.c_str() : "")));
      const TopologyReport report = verifyTopology(result.mesh, domain);
      QVERIFY2(report.ok(), qPrintable(QString::fromStdString(random.description +
                                                              (cleanup ? " (cleaned)" : " (raw)") +
                                                              ": " + report.summary())));
    }
  }
};

QTEST_APPLESS_MAIN(TestFrontRandom)
#include "test_front_random.moc"
