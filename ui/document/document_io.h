#pragma once

#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

#include "core/domain/domain.h"
#include "core/io/file_io.h"
#include "core/mesh/tri_mesh.h"
#include "core/pipeline/mesh_options.h"

// Reading, saving and exporting what a Document holds, without widgets. Errors come back as a
// message (the reader's own, naming file, line and problem) and leave the document untouched.
namespace fm::ui {

class Document;

struct LoadedFile {
  Domain domain;
  std::shared_ptr<const TriMesh> mesh;
  std::optional<MeshOptions> options;  // only project files carry options
};

struct LoadResult {
  std::optional<LoadedFile> file;
  QString error;  // set when file is empty
};

// `options` say how a .geojson's lon/lat become kilometres.
LoadResult loadFile(const QString& path, const ReadOptions& options = {});

// What a project file holds, taken from a document cheaply (the mesh is shared, not copied), so
// that another thread can write it while the document goes on changing.
struct ProjectSnapshot {
  Domain domain;
  std::shared_ptr<const TriMesh> mesh;
  MeshOptions options;
};
ProjectSnapshot snapshotOf(const Document& document);

// Writes a project (.fmproj) through a temporary file that replaces the target only once it is
// complete, so a failed save never destroys the previous file. Returns an error message or "".
// The snapshot overload touches no document nor widget: it may run on any thread.
QString saveProject(const Document& document, const QString& path);
QString saveProject(const ProjectSnapshot& snapshot, const QString& path);

// Writes by extension: .fmproj .poly .node .ele .msh .svg (core writers), .vtu (VTK's XML
// writer, with the per-triangle quality and tags). Returns an error message or "".
QString exportFile(const Document& document, const QString& path);

// Files the editor opens, for dialogs and drag & drop.
QStringList openableSuffixes();
bool isOpenable(const QString& path);
QString openFilter();
QString exportFilter();

}  // namespace fm::ui
