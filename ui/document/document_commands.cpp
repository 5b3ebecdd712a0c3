#include "ui/document/document_commands.h"

#include <atomic>

#include "ui/document/document.h"

namespace fm::ui {

namespace {
constexpr int kMoveVerticesId = 1001;
}

int nextDragId() {
  static std::atomic<int> counter{0};
  return ++counter;
}

EditDomainCommand::EditDomainCommand(Document& document, const QString& text, Domain after)
    : QUndoCommand(text),
      document_(document),
      before_(document.domain()),
      after_(std::move(after)) {}

void EditDomainCommand::undo() {
  document_.setDomain(before_);
}
void EditDomainCommand::redo() {
  document_.setDomain(after_);
}

namespace {
QString moveText(size_t vertices, size_t holes) {
  if (vertices == 0)
    return holes == 1 ? QObject::tr("Move hole point") : QObject::tr("Move hole points");
  if (vertices == 1 && holes == 0) return QObject::tr("Move vertex");
  return QObject::tr("Move %n vertices", nullptr, static_cast<int>(vertices));
}
}  // namespace

MovePointsCommand::MovePointsCommand(Document& document, std::vector<int> vertices,
                                     std::vector<int> holes, std::vector<Vec2> from,
                                     std::vector<Vec2> to, int dragId)
    : QUndoCommand(moveText(vertices.size(), holes.size())),
      document_(document),
      vertices_(std::move(vertices)),
      holes_(std::move(holes)),
      from_(std::move(from)),
      to_(std::move(to)),
      dragId_(dragId) {}

void MovePointsCommand::apply(const std::vector<Vec2>& positions) {
  const auto split = positions.begin() + static_cast<std::ptrdiff_t>(vertices_.size());
  if (!vertices_.empty())
    document_.moveVertices(vertices_, std::vector<Vec2>(positions.begin(), split));
  if (!holes_.empty()) document_.moveHoles(holes_, std::vector<Vec2>(split, positions.end()));
}

void MovePointsCommand::undo() {
  apply(from_);
}
void MovePointsCommand::redo() {
  apply(to_);
}
int MovePointsCommand::id() const {
  return kMoveVerticesId;
}

bool MovePointsCommand::mergeWith(const QUndoCommand* other) {
  const auto* move = static_cast<const MovePointsCommand*>(other);
  if (move->dragId_ != dragId_ || move->vertices_ != vertices_ || move->holes_ != holes_)
    return false;
  to_ = move->to_;
  return true;
}

SetTargetSizeCommand::SetTargetSizeCommand(Document& document, std::vector<int> vertices,
                                           double size)
    : QUndoCommand(size > 0 ? QObject::tr("Set target size") : QObject::tr("Clear target size")),
      document_(document),
      vertices_(std::move(vertices)),
      size_(size) {
  for (int v : vertices_)
    before_.push_back(document.domain().vertices[static_cast<size_t>(v)].targetSize);
}

void SetTargetSizeCommand::undo() {
  document_.setTargetSizes(vertices_, before_);
}
void SetTargetSizeCommand::redo() {
  document_.setTargetSizes(vertices_, std::vector<double>(vertices_.size(), size_));
}

SetMeshCommand::SetMeshCommand(Document& document, const QString& text,
                               std::shared_ptr<const TriMesh> mesh,
                               std::shared_ptr<const Domain> source,
                               std::shared_ptr<const PartitionTree> partition)
    : QUndoCommand(text),
      document_(document),
      beforeMesh_(document.mesh()),
      beforeSource_(document.meshSource()),
      beforePartition_(document.partition()),
      afterMesh_(std::move(mesh)),
      afterSource_(std::move(source)),
      afterPartition_(std::move(partition)) {}

void SetMeshCommand::undo() {
  document_.setMesh(beforeMesh_, beforeSource_, beforePartition_);
}
void SetMeshCommand::redo() {
  document_.setMesh(afterMesh_, afterSource_, afterPartition_);
}

}  // namespace fm::ui
