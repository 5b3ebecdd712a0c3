#pragma once

#include <QDateTime>
#include <QLockFile>
#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <future>
#include <memory>
#include <vector>

namespace fm::ui {

class Document;
struct ProjectSnapshot;

// Keeps a copy of a modified document in a recovery file, so that a crash loses at most the last
// interval's work: written every interval (60 s) and when asked (before a mesh run), only when the
// document has changes the file does not hold yet; removed once nothing is unsaved (a save, an
// undo back to the saved state, New, Open) and when the session ends cleanly.
// Each session holds a lock file beside its recovery file; a recovery file whose lock no living
// process holds was left by a session that did not end cleanly, and is offered on the next start.
// The UI thread only takes a snapshot of the document (its mesh is shared, not copied); the file
// is written on a worker thread, so autosaving a large mesh does not freeze the editor.
class Autosave : public QObject {
  Q_OBJECT

 public:
  static constexpr int kDefaultIntervalMs = 60000;

  // $FRONTMESH_RECOVERY_DIR, else "recovery" in the application's data folder.
  static QString defaultDirectory();
  // $FRONTMESH_AUTOSAVE_MS (tests set it short), else kDefaultIntervalMs.
  static int defaultIntervalMs();

  Autosave(Document& document, const QString& directory, int intervalMs, QObject* parent = nullptr);
  // A clean end: the recovery file goes.
  ~Autosave() override;

  // Writes the recovery file if the document has changes it does not hold yet, and waits for it;
  // returns an error message, or "" when it wrote or had nothing to write.
  QString saveNow();
  // The same without waiting: the document as it is now is written on a worker thread (its
  // errors come by failed()). While an earlier write is still going, nothing starts: the changes
  // stay pending for the next call.
  void saveInBackground();
  // A write is going on in the background.
  bool writing() const { return write_.valid(); }
  // Waits for the write going on, if any; returns its error message, or "".
  QString waitForWrite();

  // How a snapshot is written to a path (saveProject by default; tests slow it down or watch
  // which thread runs it). It runs on the worker thread.
  using Writer = std::function<QString(const ProjectSnapshot& snapshot, const QString& path)>;
  void setWriter(Writer writer);
  // This session's recovery file (it exists only while there is something to recover).
  QString recoveryFile() const { return recoveryPath_; }
  QString directory() const { return directory_; }

  // A recovery file left by a session that did not end cleanly.
  struct Orphan {
    QString path;          // the .fmproj to read
    QString originalPath;  // the file the document came from, "" for an untitled one
    QDateTime saved;
  };
  // Newest first.
  static std::vector<Orphan> orphans(const QString& directory);
  // Removes an orphan's files (after recovering it, or when the user discards it).
  static void discard(const Orphan& orphan);

 signals:
  // The last write failed (the folder is not writable, the disk is full...).
  void failed(const QString& message);

 private:
  void removeRecoveryFile();
  void startWrite();
  // Takes the finished write's result: a failure is reported, and its changes stay pending.
  QString finishWrite();

  Document& document_;
  QString directory_;
  QString recoveryPath_;
  QString infoPath_;
  std::unique_ptr<QLockFile> lock_;
  QTimer timer_;
  bool pending_ = false;  // the document changed since the file was written
  Writer writer_;
  std::future<QString> write_;  // the write going on (valid until its result is taken)
  int writeId_ = 0;             // the number of the last write started
  bool discardWrite_ = false;   // the document was saved during the write: its file goes
};

}  // namespace fm::ui
