// The editor driven like a user: QTest mouse and key events on the real VTK view.
#include <QAbstractButton>
#include <QAction>
#include <QCheckBox>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QWheelEvent>

#include "core/io/file_io.h"
#include "ui/document/document.h"
#include "ui/document/document_commands.h"
#include "ui/document/document_io.h"
#include "ui/editor/boundary_editor.h"
#include "ui/main_window.h"
#include "ui/panels/mesher_panel.h"
#include "ui/panels/problems_panel.h"
#include "ui/panels/projection_dialog.h"
#include "ui/panels/quality_panel.h"
#include "ui/view/vtk_view.h"

using namespace fm;
using namespace fm::ui;

class TestEditorView : public QObject {
  Q_OBJECT

  MainWindow* window_ = nullptr;

  VtkView& view() { return window_->view(); }
  Document& doc() { return window_->document(); }
  QPoint at(const Vec2& world) { return view().toWidget(world).toPoint(); }
  void click(const Vec2& world, Qt::KeyboardModifiers mods = {}) {
    QTest::mouseClick(&view(), Qt::LeftButton, mods, at(world));
  }
  void use(const char* toolAction) { window_->action(toolAction)->trigger(); }
  // Pixel positions round world points: compare to within a pixel or two.
  double slack() { return 2.0 * view().worldPerPixel(); }

  void drawLoop(const char* tool, const std::vector<Vec2>& points, bool closeByClickingFirst) {
    use(tool);
    for (size_t i = 0; i + 1 < points.size(); ++i) click(points[i]);
    if (closeByClickingFirst) {
      click(points.back());
      click(points.front());
    } else {
      // A real double-click arrives as press, release, double-click, release.
      click(points.back());
      QTest::mouseDClick(&view(), Qt::LeftButton, {}, at(points.back()));
    }
  }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    window_ = new MainWindow(false);
    window_->setInteractive(false);
    window_->resize(1280, 860);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
    // Shortcuts (Ctrl+Z, F) reach an active window only.
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_));
  }

  void init() {
    doc().reset({}, nullptr, {}, {});
    // Show [-0.5, 1.5] around the unit square.
    view().setView(Vec2(0.5, 0.5), 2.0 / view().height());
  }

  void cleanupTestCase() { delete window_; }

  void drawSquareAndHole() {
    drawLoop("actionToolOuter", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
    QCOMPARE(doc().domain().vertices.size(), size_t(4));
    QCOMPARE(doc().domain().segments.size(), size_t(4));
    QCOMPARE(doc().undoStack()->count(), 1);
    QVERIFY((doc().domain().point(2) - Vec2(1, 1)).norm() < slack());

    drawLoop("actionToolHole", {{0.3, 0.3}, {0.7, 0.3}, {0.7, 0.7}, {0.3, 0.7}}, false);
    const Domain& d = doc().domain();
    QCOMPARE(d.vertices.size(), size_t(8));
    QCOMPARE(d.segments.size(), size_t(8));
    QCOMPARE(d.holes.size(), size_t(1));
    QVERIFY(d.holes[0].x() > 0.3 && d.holes[0].x() < 0.7);
    QVERIFY(d.holes[0].y() > 0.3 && d.holes[0].y() < 0.7);
    QCOMPARE(doc().undoStack()->count(), 2);
    window_->validateNow();
    QCOMPARE(window_->problemsPanel().count(), 0);

    // Undo both, redo both.
    doc().undoStack()->undo();
    QCOMPARE(doc().domain().vertices.size(), size_t(4));
    QVERIFY(doc().domain().holes.empty());
    QTest::keyClick(&view(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(doc().domain().empty());
    doc().undoStack()->redo();
    QTest::keyClick(&view(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(doc().domain().vertices.size(), size_t(8));
    QCOMPARE(doc().domain().holes.size(), size_t(1));
  }

  void keysFinishCancelAndBackUp() {
    use("actionToolConstraint");
    click({0.1, 0.1});
    click({0.5, 0.5});
    click({0.9, 0.2});
    QTest::keyClick(&view(), Qt::Key_Backspace);
    QTest::keyClick(&view(), Qt::Key_Return);
    QCOMPARE(doc().domain().vertices.size(), size_t(2));
    QCOMPARE(doc().domain().segments.size(), size_t(1));
    click({0.2, 0.8});
    click({0.8, 0.8});
    QTest::keyClick(&view(), Qt::Key_Escape);
    QCOMPARE(doc().domain().segments.size(), size_t(1));
    QVERIFY(!window_->editor().isDrawing());
  }

  void dragIsOneUndoStep() {
    drawLoop("actionToolOuter", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
    use("actionToolSelect");
    const int before = doc().undoStack()->count();
    const QPoint start = at({1, 1});
    QTest::mousePress(&view(), Qt::LeftButton, {}, start);
    for (int i = 1; i <= 10; ++i) QTest::mouseMove(&view(), start + QPoint(4 * i, 3 * i));
    QTest::mouseRelease(&view(), Qt::LeftButton, {}, start + QPoint(40, 30));
    QCOMPARE(doc().undoStack()->count(), before + 1);
    const Vec2 moved = doc().domain().point(2);
    QVERIFY((moved - view().toWorld(start + QPoint(40, 30))).norm() < slack());
    doc().undoStack()->undo();
    QVERIFY((doc().domain().point(2) - Vec2(1, 1)).norm() < slack());
  }

  void pickingHasAPixelTolerance() {
    drawLoop("actionToolOuter", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
    use("actionToolSelect");
    const QPoint corner = at({1, 1});
    QTest::mouseClick(&view(), Qt::LeftButton, {}, corner + QPoint(5, -4));
    QCOMPARE(window_->editor().selection().vertices, std::set<int>{2});
    QTest::mouseClick(&view(), Qt::LeftButton, {}, corner + QPoint(16, -16));
    QVERIFY(window_->editor().selection().empty());
    // On a segment, away from its ends.
    QTest::mouseClick(&view(), Qt::LeftButton, {}, at({0.5, 0}) + QPoint(0, 6));
    QCOMPARE(window_->editor().selection().segments, std::set<int>{0});
    QVERIFY(window_->editor().selection().vertices.empty());
  }

  void insertThenDelete() {
    drawLoop("actionToolOuter", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
    use("actionToolInsert");
    click({0.5, 0.0});
    QCOMPARE(doc().domain().vertices.size(), size_t(5));
    QCOMPARE(doc().domain().segments.size(), size_t(5));
    // The new vertex is selected; Delete removes it and closes the gap.
    window_->action("actionDelete")->trigger();
    QCOMPARE(doc().domain().vertices.size(), size_t(4));
    QCOMPARE(doc().domain().segments.size(), size_t(4));
  }

  void boxSelectThenDeleteLoop() {
    drawLoop("actionToolOuter", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
    drawLoop("actionToolHole", {{0.3, 0.3}, {0.7, 0.3}, {0.7, 0.7}, {0.3, 0.7}}, true);
    use("actionToolSelect");
    const QPoint a = at({0.2, 0.2});
    const QPoint b = at({0.8, 0.8});
    QTest::mousePress(&view(), Qt::LeftButton, {}, a);
    QTest::mouseMove(&view(), (a + b) / 2);
    QTest::mouseMove(&view(), b);
    QTest::mouseRelease(&view(), Qt::LeftButton, {}, b);
    QCOMPARE(window_->editor().selection().vertices.size(), size_t(4));
    QCOMPARE(window_->editor().selection().holes.size(), size_t(1));
    window_->action("actionDeleteLoop")->trigger();
    QCOMPARE(doc().domain().vertices.size(), size_t(4));
    QVERIFY(doc().domain().holes.empty());
  }

  void liveValidationMarksCrossings() {
    // A bow tie: segments 0 and 2 cross at (0.5, 0.5).
    drawLoop("actionToolOuter", {{0, 0}, {1, 1}, {1, 0}, {0, 1}}, true);
    window_->validateNow();
    QVERIFY(window_->problemsPanel().count() > 0);
    bool crossing = false;
    for (const DomainIssue& issue : window_->issues())
      crossing = crossing || issue.kind == DomainIssue::Kind::CrossingSegments;
    QVERIFY(crossing);
    auto* label = window_->statusBar()->findChild<QLabel*>("problemLabel");
    QVERIFY(label);
    QVERIFY2(label->text().contains("cross"), qPrintable(label->text()));
  }

  void wheelZoomsAboutTheCursor() {
    const QPointF cursor(200, 150);
    const Vec2 before = view().toWorld(cursor);
    const double scale = view().worldPerPixel();
    QWheelEvent wheel(cursor, view().mapToGlobal(cursor), QPoint(), QPoint(0, 240), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view(), &wheel);
    QVERIFY(view().worldPerPixel() < scale * 0.75);
    const Vec2 after = view().toWorld(cursor);
    QVERIFY((after - before).norm() < 1e-9);
  }

  void middleDragPans() {
    const Vec2 centre = view().viewCenter();
    const double s = view().worldPerPixel();
    const QPoint start(300, 300);
    QTest::mousePress(&view(), Qt::MiddleButton, {}, start);
    QTest::mouseMove(&view(), start + QPoint(50, 20));
    QTest::mouseRelease(&view(), Qt::MiddleButton, {}, start + QPoint(50, 20));
    QVERIFY((view().viewCenter() - (centre + Vec2(-50 * s, 20 * s))).norm() < 1e-9);
  }

  void fitShowsEverything() {
    drawLoop("actionToolOuter", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
    view().setView(Vec2(40, 40), 1e-4);
    QTest::keyClick(&view(), Qt::Key_F);
    const BBox visible = view().visibleBox();
    QVERIFY(visible.contains(Vec2(0, 0)) && visible.contains(Vec2(1, 1)));
    QVERIFY(visible.size().maxCoeff() < 2.0);
  }

  void saveAndReopen() {
    drawLoop("actionToolOuter", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
    drawLoop("actionToolHole", {{0.3, 0.3}, {0.7, 0.3}, {0.7, 0.7}, {0.3, 0.7}}, true);
    const Domain drawnDomain = doc().domain();
    QTemporaryDir dir;
    const QString path = dir.filePath("drawn.poly");
    QVERIFY(window_->exportTo(path));
    doc().reset({}, nullptr, {}, {});
    QVERIFY(window_->openFile(path));
    const Domain& d = doc().domain();
    QCOMPARE(d.vertices.size(), drawnDomain.vertices.size());
    QCOMPARE(d.segments.size(), drawnDomain.segments.size());
    QCOMPARE(d.holes.size(), size_t(1));
    for (size_t v = 0; v < d.vertices.size(); ++v)
      QVERIFY((d.vertices[v].position - drawnDomain.vertices[v].position).norm() < 1e-9);
    QVERIFY(!doc().isModified());
  }

  void saveProjectAndReopen() {
    drawLoop("actionToolOuter", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
    drawLoop("actionToolHole", {{0.3, 0.3}, {0.7, 0.3}, {0.7, 0.7}, {0.3, 0.7}}, true);
    auto mesh = std::make_shared<TriMesh>();
    for (const DomainVertex& v : doc().domain().vertices) mesh->addPoint(v.position);
    mesh->addTriangle(0, 1, 5);
    mesh->addTriangle(0, 5, 4);
    doc().undoStack()->push(new SetMeshCommand(doc(), "mesh", mesh, nullptr));
    MeshOptions options;
    options.size.automatic = false;
    options.size.h = 0.125;
    options.cleanup = false;
    doc().setOptions(options);
    const Domain drawnDomain = doc().domain();
    QVERIFY(doc().isModified());
    QTemporaryDir dir;
    const QString path = dir.filePath("drawn.fmproj");
    QVERIFY(window_->saveTo(path));
    QVERIFY(!doc().isModified());
    QVERIFY(window_->windowTitle().startsWith("drawn.fmproj"));

    doc().reset({}, nullptr, {}, {});
    QVERIFY(window_->openFile(path));
    const Domain& d = doc().domain();
    QCOMPARE(d.vertices.size(), drawnDomain.vertices.size());
    QCOMPARE(d.segments.size(), drawnDomain.segments.size());
    QCOMPARE(d.holes.size(), size_t(1));
    for (size_t v = 0; v < d.vertices.size(); ++v)
      QCOMPARE(d.vertices[v].position, drawnDomain.vertices[v].position);
    QVERIFY(doc().hasMesh());
    QCOMPARE(doc().mesh()->numTriangles(), 2);
    QCOMPARE(doc().options().size.automatic, false);
    QCOMPARE(doc().options().size.h, 0.125);
    QCOMPARE(doc().options().cleanup, false);
    QCOMPARE(doc().filePath(), QFileInfo(path).absoluteFilePath());
  }

  void exportsByExtension_data() {
    QTest::addColumn<QString>("name");
    QTest::newRow("svg") << "figure.svg";
    QTest::newRow("poly") << "domain.poly";
    QTest::newRow("ele") << "mesh.ele";
    QTest::newRow("vtu") << "mesh.vtu";
    QTest::newRow("png") << "view.png";
  }
  void exportsByExtension() {
    QFETCH(QString, name);
    drawLoop("actionToolOuter", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
    auto mesh = std::make_shared<TriMesh>();
    for (const DomainVertex& v : doc().domain().vertices) mesh->addPoint(v.position);
    mesh->addTriangle(0, 1, 2);
    mesh->addTriangle(0, 2, 3);
    mesh->segments = doc().domain().segments;
    mesh->buildAdjacency();
    doc().undoStack()->push(new SetMeshCommand(doc(), "mesh", mesh, nullptr));
    QTemporaryDir dir;
    const QString path = dir.filePath(name);
    QVERIFY(window_->exportTo(path));
    QVERIFY(QFileInfo(path).size() > 0);
    // Nothing but the target is left behind (Triangle's mesh comes with its .node and, for
    // the segments, a .poly).
    QStringList expected{name};
    if (name.endsWith(".ele"))
      expected << "mesh.node"
               << "mesh.poly";
    QStringList found = QDir(dir.path()).entryList(QDir::Files | QDir::Hidden);
    expected.sort();
    found.sort();
    QCOMPARE(found, expected);
  }

  void exportWithoutMeshFails() {
    drawLoop("actionToolOuter", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
    QTemporaryDir dir;
    QVERIFY(!window_->exportTo(dir.filePath("mesh.vtu")));
    QVERIFY(!QFileInfo::exists(dir.filePath("mesh.vtu")));
  }

  void dropOpensTheFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath("dropped.poly");
    {
      Domain d;
      d.addLoop({{0, 0}, {2, 0}, {2, 1}, {0, 1}, {-1, 0.5}});
      Document source;
      source.reset(d, nullptr, {}, {});
      QVERIFY(exportFile(source, path).isEmpty());
    }
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(path)});
    const QPoint centre = window_->rect().center();
    QDragEnterEvent enter(centre, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_, &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(centre, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_, &drop);
    QTRY_COMPARE(doc().domain().vertices.size(), size_t(5));
    QCOMPARE(QFileInfo(doc().filePath()).fileName(), QString("dropped.poly"));
    // A file the editor cannot open is not accepted.
    QMimeData other;
    other.setUrls({QUrl::fromLocalFile(dir.filePath("notes.txt"))});
    QDragEnterEvent refused(centre, Qt::CopyAction, &other, Qt::LeftButton, Qt::NoModifier);
    refused.setAccepted(false);
    QApplication::sendEvent(window_, &refused);
    QVERIFY(!refused.isAccepted());
  }

  // A GeoJSON outline or an SVG drawing opens from the Open dialog's filter and by drag and
  // drop; a broken one is reported with the reader's message and the document stays as it was.
  void outlinesAreImportedByDropAndOpen_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QByteArray>("broken");
    QTest::newRow("geojson")
        << QString(FRONTMESH_TEST_DATA "/real/florida_10m.geojson")
        << QByteArray("{\"type\": \"FeatureCollection\", \"features\": [\n  {\"type\": \n");
    QTest::newRow("svg") << QString(FRONTMESH_TEST_DATA "/svg/gear.svg")
                         << QByteArray(
                                "<svg xmlns=\"http://www.w3.org/2000/svg\">\n<path d=\"M 0 0 L\n");
  }

  void outlinesAreImportedByDropAndOpen() {
    QFETCH(QString, file);
    QFETCH(QByteArray, broken);
    const QString suffix = QFileInfo(file).suffix();
    QVERIFY(openFilter().contains("*." + suffix));
    QVERIFY(openFilter().section(";;", 0, 0).contains("*." + suffix));  // "All supported files"
    QVERIFY(isOpenable("/some/where/Outline." + suffix.toUpper()));
    const size_t vertices = fm::readFile(file.toStdString()).domain.vertices.size();
    QVERIFY(vertices > 10);
    auto drop = [this](const QString& path) {
      QMimeData mime;
      mime.setUrls({QUrl::fromLocalFile(path)});
      const QPoint centre = window_->rect().center();
      QDragEnterEvent enter(centre, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
      enter.setAccepted(false);
      QApplication::sendEvent(window_, &enter);
      QDropEvent dropped(centre, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(window_, &dropped);
      return enter.isAccepted();
    };
    QVERIFY(drop(file));
    QTRY_COMPARE(doc().domain().vertices.size(), vertices);
    QCOMPARE(QFileInfo(doc().filePath()).fileName(), QFileInfo(file).fileName());

    QTemporaryDir dir;
    const QString bad = dir.filePath("broken." + suffix);
    QFile out(bad);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(broken);
    out.close();
    QVERIFY(drop(bad));
    auto* status = window_->findChild<QLabel*>("messageLabel");
    QTRY_VERIFY(status->text().contains("broken." + suffix));
    QVERIFY2(status->text().contains("Cannot open"), qPrintable(status->text()));
    QCOMPARE(doc().domain().vertices.size(), vertices);
    QCOMPARE(QFileInfo(doc().filePath()).fileName(), QFileInfo(file).fileName());
    QVERIFY(!window_->openFile(bad));
    QCOMPARE(doc().domain().vertices.size(), vertices);
  }

  // Opening a GeoJSON outline asks how to project it: a bad zone is refused in the dialog,
  // UTM 32N gives the core's UTM coordinates, and Cancel leaves the document as it was.
  void geoJsonAsksForItsProjection() {
    const QString file = FRONTMESH_TEST_DATA "/real/italy_110m.geojson";
    fm::ReadOptions utm32;
    utm32.geojson.projection = fm::GeoProjection::Utm;
    utm32.geojson.utmZone = fm::UtmZone{32, false};
    const fm::Domain expected = fm::readFile(file.toStdString(), utm32).domain;
    window_->setInteractive(true);
    QObject scope;  // stops the timer when the test ends
    int shown = 0;
    bool refusedBadZone = false;
    // Answers the dialog once it is up: 99X first (refused, the dialog stays), then `zone`, or
    // Cancel when zone is empty.
    auto answer = [&](const QString& zone) {
      auto* timer = new QTimer(&scope);
      connect(timer, &QTimer::timeout, &scope, [&, timer, zone] {
        auto* dialog = qobject_cast<ProjectionDialog*>(QApplication::activeModalWidget());
        if (!dialog) return;
        timer->stop();
        ++shown;
        if (zone.isEmpty()) {
          dialog->reject();
          return;
        }
        auto* edit = dialog->findChild<QLineEdit*>("utmZoneEdit");
        dialog->findChild<QRadioButton*>("utmZoneButton")->setChecked(true);
        edit->setText("99X");
        dialog->accept();
        refusedBadZone =
            dialog->isVisible() && !dialog->findChild<QLabel*>("projectionProblem")->isHidden();
        edit->setText(zone);
        dialog->accept();
      });
      timer->start(20);
    };
    answer("32N");
    QVERIFY(window_->openFile(file));
    QCOMPARE(shown, 1);
    QVERIFY(refusedBadZone);
    QCOMPARE(doc().domain().vertices.size(), expected.vertices.size());
    for (size_t v = 0; v < expected.vertices.size(); ++v)
      QCOMPARE(doc().domain().vertices[v].position, expected.vertices[v].position);
    // Cancelled: nothing opens.
    answer(QString());
    QVERIFY(!window_->openFile(FRONTMESH_TEST_DATA "/real/greece_110m.geojson"));
    QCOMPARE(shown, 2);
    QCOMPARE(QFileInfo(doc().filePath()).fileName(), QString("italy_110m.geojson"));
    // The command line's --projection: no question.
    fm::GeoJsonOptions equirect;
    window_->setGeoJsonProjection(equirect);
    QVERIFY(window_->openFile(file));
    QCOMPARE(shown, 2);
    QCOMPARE(doc().domain().vertices.size(),
             fm::readFile(file.toStdString()).domain.vertices.size());
    QCOMPARE(doc().domain().vertices[0].position,
             fm::readFile(file.toStdString()).domain.vertices[0].position);
    window_->setInteractive(false);
  }

  void settingsSurviveARestart() {
    QSettings().clear();
    {
      MainWindow first(true);
      first.setInteractive(false);
      first.action("actionShowEdges")->setChecked(false);
      first.action("actionShowMarkers")->setChecked(true);
      first.qualityPanel().setBins(33);
      MeshOptions options;
      options.size.automatic = false;
      options.size.h = 0.0625;
      options.keepBoundary = true;
      first.document().setOptions(options);
      first.close();
    }
    MainWindow second(true);
    QVERIFY(!second.action("actionShowEdges")->isChecked());
    QVERIFY(second.action("actionShowMarkers")->isChecked());
    QCOMPARE(second.qualityPanel().bins(), 33);
    QCOMPARE(second.document().options().size.automatic, false);
    QCOMPARE(second.document().options().size.h, 0.0625);
    QVERIFY(second.document().options().keepBoundary);
    QVERIFY(second.mesherPanel().findChild<QCheckBox*>("keepBoundaryBox")->isChecked());
    QVERIFY(!second.document().isModified());
    QSettings().clear();
  }

  void coarseBoundaryIsResampledToH() {
    drawLoop("actionToolOuter", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
    auto* advice = window_->findChild<QWidget*>("sizeAdvice");
    QVERIFY(advice);
    QVERIFY(advice->isHidden());  // automatic sizes follow the boundary
    MeshOptions options = doc().options();
    options.size.automatic = false;
    options.size.h = 0.1;
    doc().setOptions(options);
    // The mesher splits the long segments to h itself: nothing to advise.
    QVERIFY(advice->isHidden());
    auto* keep = window_->mesherPanel().findChild<QCheckBox*>("keepBoundaryBox");
    QVERIFY(keep);
    QVERIFY(!keep->isChecked());
    QVERIFY(!keep->toolTip().isEmpty());
    keep->click();
    QVERIFY(doc().options().keepBoundary);
    // Kept as given, the mesh grades from the long segments.
    QVERIFY(!advice->isHidden());
    const int steps = doc().undoStack()->count();
    auto* button = window_->findChild<QPushButton*>("resampleToSizeButton");
    QVERIFY(button);
    button->click();
    const Domain& d = doc().domain();
    QCOMPARE(doc().undoStack()->count(), steps + 1);
    QCOMPARE(d.segments.size(), size_t(40));
    for (const Segment& s : d.segments)
      QVERIFY((d.point(s.a) - d.point(s.b)).norm() <= 0.1 + 1e-12);
    QVERIFY(advice->isHidden());
    doc().undoStack()->undo();
    QCOMPARE(doc().domain().segments.size(), size_t(4));
    QVERIFY(!advice->isHidden());
    // Ruppert takes no h: nothing to advise about it.
    MeshOptions ruppert = doc().options();
    ruppert.algorithm = Algorithm::Ruppert;
    doc().setOptions(ruppert);
    QVERIFY(advice->isHidden());
  }

  void unsavedChangesArePrompted() {
    drawLoop("actionToolOuter", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
    QVERIFY(doc().isModified());
    window_->setInteractive(true);
    int prompts = 0;
    QObject scope;  // stops any timer still waiting when the test ends
    // Answers the prompt with `button` once it is up.
    auto answer = [&](QMessageBox::StandardButton button) {
      auto* timer = new QTimer(&scope);
      connect(timer, &QTimer::timeout, &scope, [&prompts, timer, button] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (!box) return;
        ++prompts;
        timer->deleteLater();
        box->button(button)->click();
      });
      timer->start(20);
    };
    answer(QMessageBox::Cancel);
    window_->action("actionNew")->trigger();
    QCOMPARE(prompts, 1);
    QCOMPARE(doc().domain().vertices.size(), size_t(4));
    answer(QMessageBox::Discard);
    window_->action("actionNew")->trigger();
    QCOMPARE(prompts, 2);
    QVERIFY(doc().domain().empty());
    // An unmodified document is replaced without asking.
    window_->action("actionNew")->trigger();
    QCOMPARE(prompts, 2);
    window_->setInteractive(false);
  }

  void failedOpenKeepsTheDocument() {
    drawLoop("actionToolOuter", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
    QTemporaryDir dir;
    const QString path = dir.filePath("broken.poly");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("4 2 0 0\n1 0 0\n2 1 0\n");  // truncated
    file.close();
    QVERIFY(!window_->openFile(path));
    QCOMPARE(doc().domain().vertices.size(), size_t(4));
    QCOMPARE(doc().undoStack()->count(), 1);
  }

  // The Mesher dock's refusal is a message box for a user, and only a message without one.
  void aRefusedRunIsAMessageBoxOnlyForAUser() {
    // Numbered from 1 in its file, so the message numbers the segments from 1 too.
    QVERIFY(window_->openFile(FRONTMESH_TEST_DATA "/bowtie.poly"));
    int boxes = 0;
    QString boxText;
    QObject scope;
    auto* timer = new QTimer(&scope);
    connect(timer, &QTimer::timeout, &scope, [&] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
        ++boxes;
        boxText = box->text();
        box->close();
      }
    });
    timer->start(20);
    MesherPanel& mesher = window_->mesherPanel();
    QSignalSpy failed(&mesher, &MesherPanel::failed);
    mesher.startMeshing();
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 30000);
    QCOMPARE(boxes, 0);
    QVERIFY(failed.front().front().value<MeshFailure>().message.contains(
        "segments 1 and 3 cross at (0.5, 0.5)"));
    window_->setInteractive(true);
    mesher.startMeshing();
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 2, 30000);
    window_->setInteractive(false);
    QTRY_COMPARE(boxes, 1);
    QVERIFY2(boxText.contains("segments 1 and 3 cross at (0.5, 0.5)"), qPrintable(boxText));
  }
};

QTEST_MAIN(TestEditorView)
#include "test_editor_view.moc"
