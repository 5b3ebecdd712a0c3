#include "ui/document/refine_selection.h"

#include <QCoreApplication>
#include <memory>
#include <stdexcept>

#include "core/mesh/verify_topology.h"
#include "core/refine/refine_marks.h"
#include "ui/document/document.h"
#include "ui/document/document_commands.h"

namespace fm::ui {

namespace {
QString tr(const char* text) {
  return QCoreApplication::translate("fm::ui::RefineSelection", text);
}
}  // namespace

QString refineDocumentTriangles(Document& document, const std::vector<int>& triangles,
                                RefineMethod method, RefineReport* report) {
  if (!document.hasMesh()) return tr("There is no mesh to refine: mesh the domain first.");
  if (triangles.empty()) return tr("No triangles are selected.");
  const TriMesh& mesh = *document.mesh();
  std::vector<char> marks;
  try {
    marks = marksOfTriangles(mesh, triangles);
  } catch (const std::invalid_argument& e) {
    return QString::fromStdString(e.what());
  }
  MeshRefiner refiner(mesh);
  const RefineReport r = refiner.refine(marks, method);
  auto refined = std::make_shared<TriMesh>(refiner.takeMesh());
  // The refinement keeps every segment as a chain of its pieces; a mesh that no longer conforms
  // to the domain it was made from would be a wrong mesh, so it is refused, not shown.
  const std::shared_ptr<const Domain>& source = document.meshSource();
  const Domain& domain = source ? *source : document.domain();
  if (!domain.vertices.empty()) {
    const TopologyReport check = verifyTopology(*refined, domain);
    if (!check.ok())
      return tr("The refined mesh does not conform to the domain: %1")
          .arg(QString::fromStdString(check.summary(3)));
  }
  if (report) *report = r;
  const QString text =
      tr("Refine %1 triangles (%2)")
          .arg(r.marked)
          .arg(method == RefineMethod::Rivara ? tr("Rivara") : tr("red\u2013green"));
  document.undoStack()->push(
      new SetMeshCommand(document, text, std::move(refined), source, document.partition()));
  return {};
}

}  // namespace fm::ui
