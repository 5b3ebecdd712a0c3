#include "ui/document/mesh_job.h"

#include <QMetaObject>

namespace fm::ui {

namespace {
constexpr int kProgressIntervalMs = 50;
}

MeshJob::MeshJob(QObject* parent) : QObject(parent) {
  progressTimer_.setInterval(kProgressIntervalMs);
  connect(&progressTimer_, &QTimer::timeout, this,
          [this] { emit progressChanged(progress_.load(std::memory_order_relaxed)); });
}

MeshJob::~MeshJob() {
  if (cancel_) cancel_->cancel();
  if (worker_.joinable()) worker_.join();
}

bool MeshJob::start(const Domain& domain, const MeshOptions& options) {
  if (running_) return false;
  if (worker_.joinable()) worker_.join();
  running_ = true;
  cancel_ = std::make_shared<CancelToken>();
  progress_.store(0.0);
  runningSource_ = std::make_shared<const Domain>(domain);
  clock_.start();
  progressTimer_.start();
  emit started();
  emit progressChanged(0.0);
  worker_ = std::thread([this, input = runningSource_, options, token = cancel_] {
    auto result =
        std::make_shared<MeshResult>(meshDomain(*input, options, *token, [this](double p) {
          progress_.store(p, std::memory_order_relaxed);
        }));
    // Back on the GUI thread; dropped if the job is destroyed first.
    QMetaObject::invokeMethod(
        this, [this, result] { onWorkerDone(result); }, Qt::QueuedConnection);
  });
  return true;
}

void MeshJob::cancel() {
  if (running_ && cancel_) cancel_->cancel();
}

void MeshJob::onWorkerDone(std::shared_ptr<MeshResult> result) {
  if (worker_.joinable()) worker_.join();
  progressTimer_.stop();
  seconds_ = static_cast<double>(clock_.elapsed()) / 1000.0;
  result_ = std::move(result);
  source_ = runningSource_;
  runningSource_.reset();
  running_ = false;
  emit progressChanged(1.0);
  emit finished();
}

}  // namespace fm::ui
