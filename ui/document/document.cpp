#include "ui/document/document.h"

#include <QFileInfo>

namespace fm::ui {

Document::Document(QObject* parent) : QObject(parent) {
  connect(&undoStack_, &QUndoStack::cleanChanged, this, [this] { updateModified(); });
}

QString Document::displayName() const {
  return filePath_.isEmpty() ? tr("Untitled") : QFileInfo(filePath_).fileName();
}

void Document::reset(Domain domain, std::shared_ptr<const TriMesh> mesh, const MeshOptions& options,
                     const QString& filePath) {
  undoStack_.clear();
  domain_ = std::move(domain);
  mesh_ = std::move(mesh);
  meshSource_ = mesh_ ? std::make_shared<const Domain>(domain_) : nullptr;
  partition_.reset();
  options_ = options;
  optionsModified_ = false;
  unsaved_ = false;
  const bool pathChanged = filePath != filePath_;
  filePath_ = filePath;
  undoStack_.setClean();
  emit domainChanged();
  emit meshChanged();
  emit optionsChanged();
  updateStale();
  if (pathChanged) emit filePathChanged(filePath_);
  updateModified();
}

void Document::markSaved(const QString& filePath) {
  optionsModified_ = false;
  unsaved_ = false;
  undoStack_.setClean();
  if (filePath != filePath_) {
    filePath_ = filePath;
    emit filePathChanged(filePath_);
  }
  updateModified();
}

void Document::markUnsaved() {
  unsaved_ = true;
  updateModified();
}

void Document::setDomain(Domain domain) {
  domain_ = std::move(domain);
  emit domainChanged();
  updateStale();
}

void Document::moveVertices(const std::vector<int>& vertices, const std::vector<Vec2>& positions) {
  QVector<int> moved;
  moved.reserve(static_cast<qsizetype>(vertices.size()));
  for (size_t i = 0; i < vertices.size() && i < positions.size(); ++i) {
    const int v = vertices[i];
    if (v < 0 || v >= static_cast<int>(domain_.vertices.size())) continue;
    domain_.vertices[static_cast<size_t>(v)].position = positions[i];
    moved.push_back(v);
  }
  emit verticesMoved(moved);
  updateStale();
}

void Document::moveHoles(const std::vector<int>& holes, const std::vector<Vec2>& positions) {
  for (size_t i = 0; i < holes.size() && i < positions.size(); ++i) {
    const int h = holes[i];
    if (h >= 0 && h < static_cast<int>(domain_.holes.size()))
      domain_.holes[static_cast<size_t>(h)] = positions[i];
  }
  emit domainChanged();
  updateStale();
}

void Document::setTargetSizes(const std::vector<int>& vertices, const std::vector<double>& sizes) {
  QVector<int> changed;
  for (size_t i = 0; i < vertices.size() && i < sizes.size(); ++i) {
    const int v = vertices[i];
    if (v < 0 || v >= static_cast<int>(domain_.vertices.size())) continue;
    domain_.vertices[static_cast<size_t>(v)].targetSize = sizes[i];
    changed.push_back(v);
  }
  emit targetSizesChanged(changed);
  updateStale();
}

void Document::setMesh(std::shared_ptr<const TriMesh> mesh, std::shared_ptr<const Domain> source,
                       std::shared_ptr<const PartitionTree> partition) {
  mesh_ = std::move(mesh);
  partition_ = mesh_ ? std::move(partition) : nullptr;
  meshSource_ =
      mesh_ ? (source ? std::move(source) : std::make_shared<const Domain>(domain_)) : nullptr;
  emit meshChanged();
  updateStale();
}

void Document::setOptions(const MeshOptions& options) {
  options_ = options;
  optionsModified_ = true;
  emit optionsChanged();
  updateModified();
}

void Document::updateStale() {
  const bool stale = mesh_ && meshSource_ && !sameDomain(*meshSource_, domain_);
  if (stale == meshIsStale_) return;
  meshIsStale_ = stale;
  emit meshStaleChanged(stale);
}

void Document::updateModified() {
  const bool modified = isModified();
  if (modified == lastModified_) return;
  lastModified_ = modified;
  emit modifiedChanged(modified);
}

bool sameDomain(const Domain& a, const Domain& b) {
  if (a.vertices.size() != b.vertices.size() || a.segments.size() != b.segments.size() ||
      a.holes.size() != b.holes.size() || a.regions.size() != b.regions.size())
    return false;
  for (size_t i = 0; i < a.vertices.size(); ++i) {
    const DomainVertex& u = a.vertices[i];
    const DomainVertex& v = b.vertices[i];
    if (u.position != v.position || u.targetSize != v.targetSize || u.marker != v.marker)
      return false;
  }
  for (size_t i = 0; i < a.segments.size(); ++i) {
    const Segment& s = a.segments[i];
    const Segment& t = b.segments[i];
    if (s.a != t.a || s.b != t.b || s.marker != t.marker) return false;
  }
  for (size_t i = 0; i < a.holes.size(); ++i)
    if (a.holes[i] != b.holes[i]) return false;
  for (size_t i = 0; i < a.regions.size(); ++i) {
    const Region& r = a.regions[i];
    const Region& s = b.regions[i];
    if (r.point != s.point || r.attribute != s.attribute || r.maxArea != s.maxArea) return false;
  }
  return true;
}

}  // namespace fm::ui
