#include "ui/document/document_io.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <exception>
#include <filesystem>
#include <functional>

#include "core/io/file_io.h"
#include "ui/document/document.h"

namespace fm::ui {

namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("DocumentIo", text);
}

Project projectOf(const ProjectSnapshot& snapshot) {
  Project project;
  project.domain = snapshot.domain;
  if (snapshot.mesh) project.mesh = *snapshot.mesh;
  project.options = snapshot.options;
  return project;
}

Project projectOf(const Document& document) {
  return projectOf(snapshotOf(document));
}

// Writes with `write` to a temporary file next to `path` (same suffix, so writers that go by
// the extension still work), then renames it over `path`.
QString writeAtomically(const QString& path, const std::function<QString(const QString&)>& write) {
  const QFileInfo info(path);
  const QString temp = info.dir().filePath(
      QStringLiteral(".%1.part.%2").arg(info.completeBaseName(), info.suffix()));
  QString error = write(temp);
  if (error.isEmpty()) {
    std::error_code code;
    std::filesystem::rename(temp.toStdString(), path.toStdString(), code);
    if (code) error = tr("%1: %2").arg(path, QString::fromStdString(code.message()));
  }
  if (!error.isEmpty()) QFile::remove(temp);
  return error;
}

QString writeWithCore(const QString& path, const Project& project) {
  try {
    writeFile(path.toStdString(), project);
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

}  // namespace

QStringList openableSuffixes() {
  QStringList suffixes;
  for (const std::string& extension : readableExtensions())
    suffixes << QString::fromStdString(extension.substr(1));
  return suffixes;
}

bool isOpenable(const QString& path) {
  return openableSuffixes().contains(QFileInfo(path).suffix().toLower());
}

QString openFilter() {
  // "All supported" lists whatever the core reads, so a new reader shows up by itself.
  const QStringList suffixes = openableSuffixes();
  QStringList patterns;
  for (const QString& suffix : suffixes) patterns << QStringLiteral("*.") + suffix;
  QStringList filters{tr("All supported files (%1)").arg(patterns.join(' ')),
                      tr("FrontMesh projects (*.fmproj)"),
                      tr("Triangle files (*.poly *.node *.ele)"), tr("Gmsh meshes (*.msh)")};
  if (suffixes.contains("geojson")) filters << tr("GeoJSON outlines (*.geojson)");
  if (suffixes.contains("svg")) filters << tr("SVG drawings (*.svg)");
  filters << tr("All files (*)");
  return filters.join(QStringLiteral(";;"));
}

QString exportFilter() {
  return tr(
      "VTK unstructured grid (*.vtu);;Gmsh mesh (*.msh);;Triangle mesh (*.ele);;"
      "Triangle domain (*.poly);;SVG figure (*.svg);;PNG image of the view (*.png);;"
      "FrontMesh project (*.fmproj)");
}

LoadResult loadFile(const QString& path, const ReadOptions& options) {
  LoadResult result;
  if (!QFileInfo::exists(path)) {
    result.error = tr("%1: no such file").arg(path);
    return result;
  }
  try {
    Project project = readFile(path.toStdString(), options);
    LoadedFile file;
    file.domain = std::move(project.domain);
    if (project.mesh) {
      auto mesh = std::make_shared<TriMesh>(std::move(*project.mesh));
      if (!mesh->hasAdjacency()) mesh->buildAdjacency();
      file.mesh = std::move(mesh);
    }
    if (QFileInfo(path).suffix().toLower() == "fmproj") file.options = project.options;
    result.file = std::move(file);
  } catch (const std::exception& e) {
    result.error = QString::fromStdString(e.what());
  }
  return result;
}

ProjectSnapshot snapshotOf(const Document& document) {
  return {document.domain(), document.mesh(), document.options()};
}

QString saveProject(const ProjectSnapshot& snapshot, const QString& path) {
  const Project project = projectOf(snapshot);
  return writeAtomically(path, [&](const QString& temp) { return writeWithCore(temp, project); });
}

QString saveProject(const Document& document, const QString& path) {
  return saveProject(snapshotOf(document), path);
}

QString exportFile(const Document& document, const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  const bool needsMesh = suffix == "vtu" || suffix == "ele" || suffix == "node";
  if (needsMesh && !document.hasMesh())
    return tr("There is no mesh to export to %1: mesh the domain first.").arg(path);
  const QStringList coreSuffixes{"fmproj", "poly", "msh", "svg", "vtu"};
  if (coreSuffixes.contains(suffix)) {
    const Project project = projectOf(document);
    return writeAtomically(path, [&](const QString& temp) { return writeWithCore(temp, project); });
  }
  // The .node/.ele pair is written side by side under one base name.
  if (suffix == "ele" || suffix == "node") return writeWithCore(path, projectOf(document));
  return tr("%1: cannot export to .%2 files (use .vtu, .msh, .ele, .poly, .svg, .png or .fmproj)")
      .arg(path, suffix);
}

}  // namespace fm::ui
