#pragma once

#include <QCoreApplication>
#include <QString>
#include <QStringList>
#include <vector>

#include "core/pipeline/mesh_pipeline.h"

namespace fm::ui {

// What a mesh run that did not succeed tells the user, the same from the Mesher dock and from
// the command line: a title and a message that says what and where (the domain's errors, at most
// a handful listed, or the mesher's error with its position).
struct MeshFailure {
  Q_DECLARE_TR_FUNCTIONS(MeshFailure)

 public:
  QString title;
  QString message;

  // idBase: the domain's (Domain::idBase), so that ids read as in the file it came from.
  static MeshFailure describe(const MeshResult& result, int idBase);
};

// The domain's errors, one per line, at most a handful and then how many more.
QStringList domainErrorLines(const std::vector<DomainIssue>& issues, int idBase);

}  // namespace fm::ui
