// Nothing lost in the editor: a modified document is autosaved to a recovery file (only while
// something is unsaved), and after the editor is killed the next start recovers it.
#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QMessageBox>
#include <QProcess>
#include <QSemaphore>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <csignal>
#include <thread>

#include "core/io/file_io.h"
#include "support/test_domains.h"
#include "ui/document/autosave.h"
#include "ui/document/document.h"
#include "ui/document/document_commands.h"
#include "ui/document/document_io.h"
#include "ui/main_window.h"

using namespace fm;
using namespace fm::ui;

class TestRecovery : public QObject {
  Q_OBJECT

  QTemporaryDir home_;

  static QString frontmesh() {
    return QCoreApplication::applicationDirPath() + "/../app/frontmesh";
  }

  QProcessEnvironment environment(const QString& recoveryDir) const {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    // Saved options and layouts of whoever runs the tests stay out of it.
    env.insert("XDG_CONFIG_HOME", home_.filePath("config"));
    env.insert("XDG_DATA_HOME", home_.filePath("data"));
    env.insert("FRONTMESH_RECOVERY_DIR", recoveryDir);
    env.insert("FRONTMESH_AUTOSAVE_MS", "200");
    return env;
  }

  static QStringList recoveryFiles(const QString& dir) {
    return QDir(dir).entryList({"session-*.fmproj"}, QDir::Files);
  }

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void autosavesOnlyWhatIsUnsaved() {
    QTemporaryDir dir;
    Document document;
    document.reset(test::squareMinusCircle(0.25), nullptr, {}, "/somewhere/square.poly");
    QString recoveryFile;
    {
      Autosave autosave(document, dir.path(), 3600000);
      recoveryFile = autosave.recoveryFile();
      // Nothing unsaved: nothing written.
      QVERIFY(autosave.saveNow().isEmpty());
      QVERIFY(!QFile::exists(recoveryFile));

      Domain edited = document.domain();
      edited.vertices[0].position += Vec2(0.125, 0.0);
      document.undoStack()->push(new EditDomainCommand(document, "Edit", edited));
      QVERIFY(autosave.saveNow().isEmpty());
      QVERIFY(QFile::exists(recoveryFile));
      QVERIFY(sameDomain(readFile(recoveryFile.toStdString()).domain, edited));
      // This session is alive: its file is nobody's orphan.

      // Undone back to the saved state: nothing to recover.
      document.undoStack()->undo();
      QVERIFY(!QFile::exists(recoveryFile));
      document.undoStack()->redo();
      QVERIFY(autosave.saveNow().isEmpty());
      QVERIFY(QFile::exists(recoveryFile));
      // Saved: the same.
      document.markSaved("/somewhere/square.fmproj");
      QVERIFY(!QFile::exists(recoveryFile));

      // Options are part of the document too.
      MeshOptions options = document.options();
      options.algorithm = Algorithm::DivideAndConquer;
      document.setOptions(options);
      QVERIFY(autosave.saveNow().isEmpty());
      QVERIFY(QFile::exists(recoveryFile));
      QCOMPARE(readFile(recoveryFile.toStdString()).options.algorithm, Algorithm::DivideAndConquer);
    }
    // A clean end takes its recovery file and its lock with it.
    QVERIFY(!QFile::exists(recoveryFile));
    QVERIFY(QDir(dir.path()).entryList(QDir::Files).isEmpty());
  }

  // The UI thread only takes a snapshot: the file is written on another thread, as the document
  // was when asked, and what changes meanwhile is written next time.
  void autosaveWritesOnAWorkerThread() {
    QTemporaryDir dir;
    Document document;
    document.reset(test::squareMinusCircle(0.25), nullptr, {}, "/somewhere/square.poly");
    Autosave autosave(document, dir.path(), 3600000);
    // A write that holds until released (5 s at most): on the UI thread, saveInBackground would
    // wait for it.
    QSemaphore release;
    std::thread::id writerThread;
    autosave.setWriter([&](const ProjectSnapshot& snapshot, const QString& path) {
      writerThread = std::this_thread::get_id();
      release.tryAcquire(1, 5000);
      return saveProject(snapshot, path);
    });
    Domain edited = document.domain();
    edited.vertices[0].position += Vec2(0.125, 0.0);
    document.undoStack()->push(new EditDomainCommand(document, "Edit", edited));
    QElapsedTimer clock;
    clock.start();
    autosave.saveInBackground();
    const qint64 returnedMs = clock.elapsed();
    const bool wasWriting = autosave.writing();
    Domain later = edited;
    later.vertices[0].position += Vec2(0.0625, 0.0);
    document.undoStack()->push(new EditDomainCommand(document, "Edit", later));
    release.release();
    QVERIFY(autosave.waitForWrite().isEmpty());
    QVERIFY2(returnedMs < 2500, qPrintable(QString("returned after %1 ms").arg(returnedMs)));
    QVERIFY(wasWriting);
    QVERIFY(!autosave.writing());
    QVERIFY(writerThread != std::thread::id());
    QVERIFY(writerThread != std::this_thread::get_id());
    QVERIFY(sameDomain(readFile(autosave.recoveryFile().toStdString()).domain, edited));
    release.release();
    QVERIFY(autosave.saveNow().isEmpty());
    QVERIFY(sameDomain(readFile(autosave.recoveryFile().toStdString()).domain, later));

    // A failed background write is reported on the UI thread, and its changes stay pending.
    QSignalSpy failures(&autosave, &Autosave::failed);
    autosave.setWriter([](const ProjectSnapshot&, const QString&) { return QString("disk full"); });
    later.vertices[0].position += Vec2(0.0625, 0.0);
    document.undoStack()->push(new EditDomainCommand(document, "Edit", later));
    autosave.saveInBackground();
    QTRY_COMPARE(failures.size(), 1);
    QCOMPARE(failures.at(0).at(0).toString(), QString("disk full"));
    QVERIFY(!autosave.writing());
    autosave.setWriter([](const ProjectSnapshot& snapshot, const QString& path) {
      return saveProject(snapshot, path);
    });
    QVERIFY(autosave.saveNow().isEmpty());
    QVERIFY(sameDomain(readFile(autosave.recoveryFile().toStdString()).domain, later));
  }

  void aSaveDuringAWriteDoesNotWaitForIt() {
    QTemporaryDir dir;
    Document document;
    document.reset(test::squareMinusCircle(0.25), nullptr, {}, "/somewhere/square.poly");
    Autosave autosave(document, dir.path(), 3600000);
    QSemaphore release;
    autosave.setWriter([&](const ProjectSnapshot& snapshot, const QString& path) {
      release.tryAcquire(1, 5000);
      return saveProject(snapshot, path);
    });
    Domain edited = document.domain();
    edited.vertices[0].position += Vec2(0.125, 0.0);
    document.undoStack()->push(new EditDomainCommand(document, "Edit", edited));
    autosave.saveInBackground();
    QVERIFY(autosave.writing());
    // The user saves while the write holds: nothing is unsaved, and the Save does not wait.
    QElapsedTimer clock;
    clock.start();
    document.markSaved("/somewhere/square.fmproj");
    const qint64 returnedMs = clock.elapsed();
    QVERIFY(!document.isModified());
    QVERIFY(autosave.writing());
    release.release();
    // When the write ends, the file it wrote goes.
    QTRY_VERIFY(!autosave.writing());
    QVERIFY2(returnedMs < 2500, qPrintable(QString("returned after %1 ms").arg(returnedMs)));
    QVERIFY(!QFile::exists(autosave.recoveryFile()));
    // The next change is written again.
    edited.vertices[0].position += Vec2(0.0625, 0.0);
    document.undoStack()->push(new EditDomainCommand(document, "Edit", edited));
    release.release();
    QVERIFY(autosave.saveNow().isEmpty());
    QVERIFY(sameDomain(readFile(autosave.recoveryFile().toStdString()).domain, edited));
  }

  void killedEditorIsRecovered() {
    QTemporaryDir recovery;
    const QString sample = FRONTMESH_SAMPLES "/square_circle_hole.poly";
    QProcess editor;
    editor.setProcessEnvironment(environment(recovery.path()));
    // Two edits a user could make: another algorithm, and a mesh.
    editor.start(frontmesh(), {sample, "--algorithm", "dc", "--mesh"});
    QVERIFY(editor.waitForStarted());

    // The autosave of the meshed document.
    auto autosavedMesh = [&]() -> int {
      const QStringList files = recoveryFiles(recovery.path());
      if (files.size() != 1) return 0;
      try {
        const Project project = readFile(QDir(recovery.path()).filePath(files[0]).toStdString());
        return project.mesh ? project.mesh->numTriangles() : 0;
      } catch (const std::exception&) {
        return 0;
      }
    };
    QTRY_VERIFY_WITH_TIMEOUT(autosavedMesh() > 0, 60000);
    const int triangles = autosavedMesh();
    QCOMPARE(editor.state(), QProcess::Running);

    ::kill(static_cast<pid_t>(editor.processId()), SIGKILL);
    QVERIFY(editor.waitForFinished(10000));
    QCOMPARE(editor.exitStatus(), QProcess::CrashExit);
    QCOMPARE(recoveryFiles(recovery.path()).size(), 1);

    // The next start offers it; put off, it stays for the start after.
    qputenv("FRONTMESH_RECOVERY_DIR", recovery.path().toLocal8Bit());
    {
      MainWindow window(false);
      QString question;
      QTimer::singleShot(0, &window, [&question] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        QVERIFY(box);
        question = box->text();
        for (QAbstractButton* b : box->buttons())
          if (b->text() == "Not Now") b->click();
      });
      QVERIFY(!window.recoverCrashedSession(true));
      QVERIFY2(question.contains("square_circle_hole.poly"), qPrintable(question));
      QVERIFY(!window.document().isModified());
    }
    qunsetenv("FRONTMESH_RECOVERY_DIR");
    QCOMPARE(recoveryFiles(recovery.path()).size(), 1);

    // Recovered without asking, and exported to look at.
    QTemporaryDir out;
    const QString exported = out.filePath("recovered.fmproj");
    QProcess restarted;
    restarted.setProcessEnvironment(environment(recovery.path()));
    restarted.start(frontmesh(), {"--recover", "--export", exported});
    QVERIFY(restarted.waitForFinished(60000));
    QVERIFY2(restarted.exitCode() == 0, restarted.readAllStandardError().constData());
    const Project project = readFile(exported.toStdString());
    QVERIFY(sameDomain(project.domain, readFile(sample.toStdString()).domain));
    QVERIFY(project.mesh);
    QCOMPARE(project.mesh->numTriangles(), triangles);
    QCOMPARE(project.options.algorithm, Algorithm::DivideAndConquer);
    // Recovered once: the orphan is gone, and the session that took it ended cleanly.
    QVERIFY(recoveryFiles(recovery.path()).isEmpty());
  }

  // The prompt's Recover takes the newest orphan into the document, modified and named after
  // its file; Discard deletes it. (An orphan here is a recovery file without a lock, as a dead
  // session leaves it once its stale lock is gone.)
  void promptRecoversOrDiscards() {
    QTemporaryDir recovery;
    Domain edited = test::squareMinusCircle(0.25);
    edited.vertices[0].position += Vec2(0.125, 0.0);
    auto plantOrphan = [&](const QString& name) {
      Document crashed;
      crashed.reset(edited, nullptr, {}, "/somewhere/square.poly");
      const QString base = QDir(recovery.path()).filePath(name);
      QVERIFY(saveProject(crashed, base + ".fmproj").isEmpty());
      QFile origin(base + ".origin");
      QVERIFY(origin.open(QIODevice::WriteOnly));
      origin.write("/somewhere/square.poly");
    };
    auto answer = [](QObject* context, const QString& button) {
      QTimer::singleShot(0, context, [button] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        QVERIFY(box);
        for (QAbstractButton* b : box->buttons())
          if (b->text() == button) b->click();
      });
    };
    qputenv("FRONTMESH_RECOVERY_DIR", recovery.path().toLocal8Bit());
    {
      MainWindow window(false);
      plantOrphan("session-1-1");
      answer(&window, "Recover");
      QVERIFY(window.recoverCrashedSession(true));
      QVERIFY(sameDomain(window.document().domain(), edited));
      QVERIFY(window.document().isModified());
      QCOMPARE(window.document().filePath(), QString("/somewhere/square.poly"));
      QVERIFY(!QFile::exists(recovery.filePath("session-1-1.fmproj")));
      // This session keeps it now, in its own file.
      QVERIFY(QFile::exists(window.autosave().recoveryFile()));
      QVERIFY(Autosave::orphans(recovery.path()).empty());

      plantOrphan("session-2-2");
      const Domain before = window.document().domain();
      answer(&window, "Discard");
      QVERIFY(!window.recoverCrashedSession(true));
      QVERIFY(!QFile::exists(recovery.filePath("session-2-2.fmproj")));
      QVERIFY(!QFile::exists(recovery.filePath("session-2-2.origin")));
      QVERIFY(sameDomain(window.document().domain(), before));
    }
    qunsetenv("FRONTMESH_RECOVERY_DIR");
  }

  // Where no session crashed there is nothing to offer.
  void aCleanFolderOffersNothing() {
    QTemporaryDir recovery;
    qputenv("FRONTMESH_RECOVERY_DIR", recovery.path().toLocal8Bit());
    MainWindow window(false);
    window.setInteractive(false);
    QVERIFY(!window.recoverCrashedSession(false));
    qunsetenv("FRONTMESH_RECOVERY_DIR");
  }
};

QTEST_MAIN(TestRecovery)
#include "test_recovery.moc"
