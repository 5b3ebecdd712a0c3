#include <QTest>
#include <algorithm>
#include <set>

#include "core/front/bucket_grid.h"
#include "core/front/front.h"
#include "core/sizing/background_size_field.h"
#include "support/random_domains.h"

using namespace fm;

class TestFront : public QObject {
  Q_OBJECT

 private slots:
  void shortestFirstWithLazyDeletion() {
    Front front;
    const int e0 = front.add(0, 1, 0, 4.0);
    const int e1 = front.add(1, 2, 0, 1.0);
    const int e2 = front.add(2, 0, 0, 9.0);
    QCOMPARE(front.size(), 3);
    QCOMPARE(front.find(1, 2), e1);
    QCOMPARE(front.find(2, 1), -1);
    front.remove(e1);  // its queue entry goes stale
    QCOMPARE(front.find(1, 2), -1);
    const int e3 = front.add(1, 3, 0, 16.0);  // reuses e1's id with a new stamp
    QCOMPARE(e3, e1);
    QCOMPARE(front.popShortest(), e0);
    QCOMPARE(front.popShortest(), e2);
    QCOMPARE(front.popShortest(), e3);
    QCOMPARE(front.popShortest(), -1);
    QCOMPARE(front.size(), 3);  // popping does not remove from the front
    front.requeue(e2, 9.0);
    QCOMPARE(front.popShortest(), e2);
  }

  void equalLengthsComeOutInIdOrder() {
    Front front;
    for (int i = 0; i < 5; ++i) front.add(i, i + 1, 0, 1.0);
    for (int i = 0; i < 5; ++i) QCOMPARE(front.popShortest(), i);
  }

  void pinchNodeKeepsSeveralOutEdges() {
    Front front;
    front.add(0, 1, 0, 1);
    front.add(0, 2, 0, 1);
    front.add(0, 3, 0, 1);
    QVERIFY(front.find(0, 1) >= 0 && front.find(0, 2) >= 0 && front.find(0, 3) >= 0);
    front.remove(front.find(0, 2));
    QVERIFY(front.find(0, 1) >= 0 && front.find(0, 2) < 0 && front.find(0, 3) >= 0);
    QCOMPARE(front.edges().size(), size_t(2));
  }

  void gridQueriesReturnEveryOverlappingItem_data() {
    QTest::addColumn<bool>("graded");
    QTest::newRow("uniform") << false;
    QTest::newRow("graded") << true;
  }
  void gridQueriesReturnEveryOverlappingItem() {
    QFETCH(bool, graded);
    const BBox bounds{Vec2(0, 0), Vec2(10, 5)};
    std::shared_ptr<SizeField> size;
    if (graded)
      size = std::make_shared<BackgroundSizeField>(
          bounds, std::vector<SizeSample>{{Vec2(1, 1), 0.01}, {Vec2(9, 4), 1.0}});
    else
      size = std::make_shared<UniformSizeField>(0.3);
    BucketGrid grid(bounds, *size);
    if (graded) QVERIFY(grid.nodeCount() > grid.leafCount());
    testing::SplitMix64 rng(7);
    std::vector<BBox> boxes;
    for (int i = 0; i < 2000; ++i) {
      const Vec2 p(rng.uniform(-0.5, 10.5), rng.uniform(-0.5, 5.5));
      const Vec2 q = p + Vec2(rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4));
      boxes.push_back({p.cwiseMin(q), p.cwiseMax(q)});
      grid.insert(i, boxes.back());
    }
    std::set<int> removed;
    for (int i = 0; i < 2000; i += 3) {
      grid.remove(i, boxes[static_cast<size_t>(i)]);
      removed.insert(i);
    }
    std::vector<int> found;
    for (int k = 0; k < 600; ++k) {
      // Half the queries reach beyond the bounds, where items beyond them are kept too.
      const Vec2 p = k % 2 ? Vec2(rng.uniform(0, 10), rng.uniform(0, 5))
                           : Vec2(rng.uniform(-1.5, 11), rng.uniform(-1.5, 6));
      const BBox query{p, p + Vec2(rng.uniform(0, 1), rng.uniform(0, 1))};
      found.clear();
      grid.query(query, found);
      std::vector<int> sorted = found;
      std::sort(sorted.begin(), sorted.end());
      QVERIFY2(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end(), "duplicates");
      for (int i = 0; i < 2000; ++i) {
        const bool expected = !removed.count(i) && boxes[static_cast<size_t>(i)].intersects(query);
        const bool got = std::binary_search(sorted.begin(), sorted.end(), i);
        if (expected) QVERIFY2(got, qPrintable(QString("item %1 missed").arg(i)));
        if (removed.count(i)) QVERIFY2(!got, qPrintable(QString("removed item %1 found").arg(i)));
      }
    }
  }
};

QTEST_APPLESS_MAIN(TestFront)
#include "test_front.moc"
