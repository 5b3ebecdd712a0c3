#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <QVector>
#include <memory>
#include <vector>

#include "core/domain/domain.h"
#include "core/mesh/tri_mesh.h"
#include "core/partition/partition_tree.h"
#include "core/pipeline/mesh_options.h"

namespace fm::ui {

// The one model of the editor: the domain being edited, the mesh made from it, the meshing
// options, the file it lives in, the undo stack. Views and panels observe its signals; edits go
// through QUndoCommands (document_commands.h) that call the setters below.
class Document : public QObject {
  Q_OBJECT

 public:
  explicit Document(QObject* parent = nullptr);

  const Domain& domain() const { return domain_; }
  // Shared so views and worker threads can hold a mesh without copying it.
  const std::shared_ptr<const TriMesh>& mesh() const { return mesh_; }
  bool hasMesh() const { return mesh_ && mesh_->numTriangles() > 0; }
  // The mesh was made from another domain than the one now shown.
  bool meshIsStale() const { return meshIsStale_; }
  // The domain the mesh was made from.
  const std::shared_ptr<const Domain>& meshSource() const { return meshSource_; }
  // The divide-and-conquer cut tree the mesh was made with (its triangles' tags are its node
  // ids); null for any other mesh.
  const std::shared_ptr<const PartitionTree>& partition() const { return partition_; }
  const MeshOptions& options() const { return options_; }

  QString filePath() const { return filePath_; }
  // The name to show in the title bar: the file name, or "Untitled".
  QString displayName() const;
  bool isModified() const { return !undoStack_.isClean() || optionsModified_ || unsaved_; }
  QUndoStack* undoStack() { return &undoStack_; }

  // Replaces everything (New, Open): clears the undo history and marks the document unmodified.
  void reset(Domain domain, std::shared_ptr<const TriMesh> mesh, const MeshOptions& options,
             const QString& filePath);
  // After a successful save.
  void markSaved(const QString& filePath);
  // Modified until saved, with an empty history: a document recovered after a crash.
  void markUnsaved();

  // The setters commands use. Each emits its signal.
  void setDomain(Domain domain);
  void moveVertices(const std::vector<int>& vertices, const std::vector<Vec2>& positions);
  void moveHoles(const std::vector<int>& holes, const std::vector<Vec2>& positions);
  void setTargetSizes(const std::vector<int>& vertices, const std::vector<double>& sizes);
  // `source` is the domain the mesh was made from (null: the current domain); `partition` the
  // cut tree that made it, if divide and conquer did.
  void setMesh(std::shared_ptr<const TriMesh> mesh, std::shared_ptr<const Domain> source = {},
               std::shared_ptr<const PartitionTree> partition = {});
  void setOptions(const MeshOptions& options);

 signals:
  // Vertices, segments, holes or regions were added, removed or renumbered.
  void domainChanged();
  // Only these vertices moved; ids are unchanged.
  void verticesMoved(const QVector<int>& vertices);
  void targetSizesChanged(const QVector<int>& vertices);
  void meshChanged();
  void meshStaleChanged(bool stale);
  void optionsChanged();
  void filePathChanged(const QString& path);
  void modifiedChanged(bool modified);

 private:
  void updateStale();
  void updateModified();

  Domain domain_;
  std::shared_ptr<const TriMesh> mesh_;
  std::shared_ptr<const Domain> meshSource_;
  std::shared_ptr<const PartitionTree> partition_;
  bool meshIsStale_ = false;
  MeshOptions options_;
  QString filePath_;
  QUndoStack undoStack_;
  bool optionsModified_ = false;
  bool unsaved_ = false;
  bool lastModified_ = false;
};

// True when both domains hold the same vertices, segments, holes and regions.
bool sameDomain(const Domain& a, const Domain& b);

}  // namespace fm::ui
