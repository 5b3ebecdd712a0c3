#include "ui/document/autosave.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <algorithm>
#include <chrono>

#include "ui/document/document.h"
#include "ui/document/document_io.h"

namespace fm::ui {

namespace {

constexpr const char* kProjectSuffix = ".fmproj";
constexpr const char* kLockSuffix = ".lock";
// Beside the project: the path of the file the document came from, in UTF-8.
constexpr const char* kInfoSuffix = ".origin";

QString sessionBase(const QString& directory) {
  return QDir(directory).filePath(QStringLiteral("session-%1-%2")
                                      .arg(QCoreApplication::applicationPid())
                                      .arg(QDateTime::currentMSecsSinceEpoch()));
}

}  // namespace

QString Autosave::defaultDirectory() {
  const QString fromEnvironment = qEnvironmentVariable("FRONTMESH_RECOVERY_DIR");
  if (!fromEnvironment.isEmpty()) return fromEnvironment;
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
      .filePath(QStringLiteral("recovery"));
}

int Autosave::defaultIntervalMs() {
  bool ok = false;
  const int ms = qEnvironmentVariableIntValue("FRONTMESH_AUTOSAVE_MS", &ok);
  return ok && ms > 0 ? ms : kDefaultIntervalMs;
}

Autosave::Autosave(Document& document, const QString& directory, int intervalMs, QObject* parent)
    : QObject(parent), document_(document), directory_(directory) {
  const QString base = sessionBase(directory);
  recoveryPath_ = base + kProjectSuffix;
  infoPath_ = base + kInfoSuffix;
  // Held for the session's life; only a dead process's lock counts as stale, however old.
  if (QDir().mkpath(directory)) {
    lock_ = std::make_unique<QLockFile>(base + kLockSuffix);
    lock_->setStaleLockTime(0);
    if (!lock_->tryLock(0)) lock_.reset();
  }
  auto changed = [this] { pending_ = true; };
  connect(&document_, &Document::domainChanged, this, changed);
  connect(&document_, &Document::verticesMoved, this, changed);
  connect(&document_, &Document::targetSizesChanged, this, changed);
  connect(&document_, &Document::meshChanged, this, changed);
  connect(&document_, &Document::optionsChanged, this, changed);
  // Nothing unsaved, nothing to recover.
  connect(&document_, &Document::modifiedChanged, this, [this](bool modified) {
    if (!modified) removeRecoveryFile();
  });
  writer_ = [](const ProjectSnapshot& snapshot, const QString& path) {
    return saveProject(snapshot, path);
  };
  timer_.setInterval(intervalMs);
  connect(&timer_, &QTimer::timeout, this, [this] { saveInBackground(); });
  timer_.start();
}

Autosave::~Autosave() {
  // A clean end: the write going on ends first, so that it cannot bring the file back.
  if (write_.valid()) write_.get();
  removeRecoveryFile();
}

void Autosave::setWriter(Writer writer) {
  waitForWrite();
  writer_ = std::move(writer);
}

QString Autosave::saveNow() {
  waitForWrite();
  if (!pending_ || !document_.isModified()) return {};
  if (!lock_) {
    const QString error = tr("Cannot autosave: the recovery folder %1 cannot be written")
                              .arg(QDir::toNativeSeparators(directory_));
    emit failed(error);
    return error;
  }
  startWrite();
  return waitForWrite();
}

void Autosave::saveInBackground() {
  if (write_.valid()) {
    if (write_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    finishWrite();
  }
  if (!pending_ || !document_.isModified()) return;
  if (!lock_) {
    emit failed(tr("Cannot autosave: the recovery folder %1 cannot be written")
                    .arg(QDir::toNativeSeparators(directory_)));
    return;
  }
  startWrite();
}

void Autosave::startWrite() {
  // What the file will hold: changes from now on are pending again.
  pending_ = false;
  const int id = ++writeId_;
  write_ = std::async(std::launch::async, [this, id, snapshot = snapshotOf(document_),
                                           origin = document_.filePath().toUtf8(), writer = writer_,
                                           project = recoveryPath_, infoPath = infoPath_] {
    QString error = writer(snapshot, project);
    if (error.isEmpty()) {
      QFile info(infoPath);
      if (info.open(QIODevice::WriteOnly | QIODevice::Truncate))
        info.write(origin);
      else
        error = tr("%1: cannot write").arg(infoPath);
    }
    // Reported on the UI thread, unless a wait took the result first (this object outlives the
    // write: its end waits for it). The result is there a moment after this returns.
    QMetaObject::invokeMethod(
        this,
        [this, id] {
          if (id == writeId_ && write_.valid()) finishWrite();
        },
        Qt::QueuedConnection);
    return error;
  });
}

QString Autosave::waitForWrite() {
  return write_.valid() ? finishWrite() : QString();
}

QString Autosave::finishWrite() {
  const QString error = write_.get();
  if (discardWrite_) {
    // Nothing was unsaved any more by the time it ended: what it wrote goes, failed or not.
    discardWrite_ = false;
    removeRecoveryFile();
    return {};
  }
  if (!error.isEmpty()) {
    pending_ = true;
    emit failed(error);
  }
  return error;
}

void Autosave::removeRecoveryFile() {
  // A write going on would bring the file back: its file goes when it ends (finishWrite), so
  // that a Save during a long write does not wait for it.
  if (write_.valid()) discardWrite_ = true;
  QFile::remove(recoveryPath_);
  QFile::remove(infoPath_);
  // The next change is written again.
  pending_ = true;
}

std::vector<Autosave::Orphan> Autosave::orphans(const QString& directory) {
  std::vector<Orphan> found;
  const QDir dir(directory);
  const QFileInfoList projects =
      dir.entryInfoList({QStringLiteral("session-*") + kProjectSuffix}, QDir::Files, QDir::Time);
  for (const QFileInfo& project : projects) {
    const QString base = dir.filePath(project.completeBaseName());
    // A lock that can be taken is a dead session's (QLockFile checks its process); a live
    // session, this one included, holds its own.
    QLockFile lock(base + kLockSuffix);
    lock.setStaleLockTime(0);
    if (!lock.tryLock(0)) continue;
    lock.unlock();
    Orphan orphan;
    orphan.path = project.absoluteFilePath();
    orphan.saved = project.lastModified();
    QFile info(base + kInfoSuffix);
    if (info.open(QIODevice::ReadOnly)) orphan.originalPath = QString::fromUtf8(info.readAll());
    found.push_back(orphan);
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const Orphan& a, const Orphan& b) { return a.saved > b.saved; });
  return found;
}

void Autosave::discard(const Orphan& orphan) {
  const QFileInfo project(orphan.path);
  const QString base = project.dir().filePath(project.completeBaseName());
  QFile::remove(orphan.path);
  QFile::remove(base + kInfoSuffix);
  QFile::remove(base + kLockSuffix);
}

}  // namespace fm::ui
