#pragma once

#include <QUndoCommand>
#include <memory>
#include <vector>

#include "core/domain/domain.h"
#include "core/mesh/tri_mesh.h"
#include "core/partition/partition_tree.h"

// The undoable edits of a Document. They work without widgets, so tests drive them directly.
namespace fm::ui {

class Document;

// Any structural edit of the domain (add a loop, insert or delete vertices, resample...): keeps
// the domain before and after, since ids shift when vertices or segments are removed.
class EditDomainCommand : public QUndoCommand {
 public:
  EditDomainCommand(Document& document, const QString& text, Domain after);
  void undo() override;
  void redo() override;

 private:
  Document& document_;
  Domain before_;
  Domain after_;
};

// Moves vertices and hole points. Consecutive moves of the same drag (same dragId, same points)
// merge into one undo step. `from` and `to` list the vertices' positions, then the holes'.
class MovePointsCommand : public QUndoCommand {
 public:
  MovePointsCommand(Document& document, std::vector<int> vertices, std::vector<int> holes,
                    std::vector<Vec2> from, std::vector<Vec2> to, int dragId);
  void undo() override;
  void redo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  void apply(const std::vector<Vec2>& positions);

  Document& document_;
  std::vector<int> vertices_;
  std::vector<int> holes_;
  std::vector<Vec2> from_;
  std::vector<Vec2> to_;
  int dragId_;
};

// Sets (or, with 0, clears) the target element size of vertices.
class SetTargetSizeCommand : public QUndoCommand {
 public:
  SetTargetSizeCommand(Document& document, std::vector<int> vertices, double size);
  void undo() override;
  void redo() override;

 private:
  Document& document_;
  std::vector<int> vertices_;
  std::vector<double> before_;
  double size_;
};

// Replaces the mesh (a meshing result, or none to clear it) and the cut tree that made it.
class SetMeshCommand : public QUndoCommand {
 public:
  SetMeshCommand(Document& document, const QString& text, std::shared_ptr<const TriMesh> mesh,
                 std::shared_ptr<const Domain> source,
                 std::shared_ptr<const PartitionTree> partition = {});
  void undo() override;
  void redo() override;

 private:
  Document& document_;
  std::shared_ptr<const TriMesh> beforeMesh_;
  std::shared_ptr<const Domain> beforeSource_;
  std::shared_ptr<const PartitionTree> beforePartition_;
  std::shared_ptr<const TriMesh> afterMesh_;
  std::shared_ptr<const Domain> afterSource_;
  std::shared_ptr<const PartitionTree> afterPartition_;
};

// A fresh id for each drag, so two drags of the same vertices stay two undo steps.
int nextDragId();

}  // namespace fm::ui
