#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <atomic>
#include <memory>
#include <thread>

#include "core/domain/domain.h"
#include "core/operation/operation.h"
#include "core/pipeline/mesh_options.h"
#include "core/pipeline/mesh_pipeline.h"

namespace fm::ui {

// Runs fm::meshDomain on a worker thread with a copy of the domain, reports progress on the GUI
// thread, and can be cancelled. One run at a time.
class MeshJob : public QObject {
  Q_OBJECT

 public:
  explicit MeshJob(QObject* parent = nullptr);
  ~MeshJob() override;

  // False when a run is already going.
  bool start(const Domain& domain, const MeshOptions& options);
  void cancel();
  bool isRunning() const { return running_; }

  // The last finished run, and the domain it meshed.
  const std::shared_ptr<MeshResult>& result() const { return result_; }
  const std::shared_ptr<const Domain>& source() const { return source_; }
  double seconds() const { return seconds_; }

 signals:
  void started();
  void progressChanged(double fraction);
  void finished();

 private:
  void onWorkerDone(std::shared_ptr<MeshResult> result);

  std::thread worker_;
  std::shared_ptr<CancelToken> cancel_;  // a fresh one per run
  std::atomic<double> progress_{0.0};
  QTimer progressTimer_;
  QElapsedTimer clock_;
  bool running_ = false;
  std::shared_ptr<MeshResult> result_;
  std::shared_ptr<const Domain> source_;
  std::shared_ptr<const Domain> runningSource_;
  double seconds_ = 0.0;
};

}  // namespace fm::ui
