// OperationError: a kind to test on, and a message whose vertex ids count as the input file
// does (renumbered after a mesher that ran on local ids).
#include <QTest>

#include "core/operation/operation_error.h"

using namespace fm;

class TestOperationError : public QObject {
  Q_OBJECT

 private slots:
  void messagesNumberVerticesFromTheFilesBase() {
    const OperationError error =
        operationError(OperationError::Kind::NoValidTriangle,
                       "no valid triangle on front edge {0}->{1}", Vec2(1, 2), {3, 14});
    QCOMPARE(error.kind, OperationError::Kind::NoValidTriangle);
    QCOMPARE(error.message, std::string("no valid triangle on front edge 3->14"));
    QCOMPARE(error.numbered(0), error.message);
    QCOMPARE(error.numbered(1), std::string("no valid triangle on front edge 4->15"));
    QCOMPARE(error.vertices, (std::vector<int>{3, 14}));
    QCOMPARE(error.where, Vec2(1, 2));
  }

  void renumberingRendersTheMessageAgain() {
    OperationError error = operationError(OperationError::Kind::VertexOutside,
                                          "isolated vertex {0} lies outside", Vec2(0, 0), {2});
    renumberVertices(error, {40});
    QCOMPARE(error.message, std::string("isolated vertex 40 lies outside"));
    QCOMPARE(error.numbered(1), std::string("isolated vertex 41 lies outside"));
    renumberVertices(error, {-1});  // a vertex the mesh does not have
    QCOMPARE(error.message, std::string("isolated vertex ? lies outside"));
  }

  void textWithoutVerticesIsKept() {
    const OperationError error =
        operationError(OperationError::Kind::InvalidOptions,
                       "the ratio {x} must be positive, not {7}", Vec2(0, 0));
    QCOMPARE(error.message, std::string("the ratio {x} must be positive, not {7}"));
    QCOMPARE(error.numbered(1), error.message);
  }

  void kindsHaveNames() {
    QCOMPARE(std::string(operationErrorKindName(OperationError::Kind::InvalidFront)),
             std::string("invalid_front"));
    QCOMPARE(std::string(operationErrorKindName(OperationError::Kind::TraceMismatch)),
             std::string("trace_mismatch"));
  }
};

QTEST_APPLESS_MAIN(TestOperationError)
#include "test_operation_error.moc"
