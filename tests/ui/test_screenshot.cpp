// Rendering against baseline images: a meshed sample in the mesh view, and the whole window.
// Xvfb with llvmpipe renders deterministically enough for a mean-difference threshold. A
// missing baseline is written into tests/ui/baselines/ for a human to look at and commit; a
// mismatch leaves the rendered image and a difference image next to the test binary.
#include <QImage>
#include <QTest>

#include "support/editor_window.h"
#include "support/image_compare.h"
#include "ui/main_window.h"
#include "ui/view/vtk_view.h"

class TestScreenshot : public QObject, fm::test::EditorWindow {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(showEditorWindow());
    QVERIFY(window_->openFile(FRONTMESH_SAMPLES "/square_circle_hole.poly"));
    QVERIFY(window_->meshNow());
    QTest::qWait(50);
  }

  void cleanupTestCase() { closeEditorWindow(); }

  void meshView() { FM_VERIFY_GOLDEN("mesh_view", window_->viewImage()); }

  void wholeWindow() { FM_VERIFY_GOLDEN("editor_window", window_->windowImage()); }
};

QTEST_MAIN(TestScreenshot)
#include "test_screenshot.moc"
