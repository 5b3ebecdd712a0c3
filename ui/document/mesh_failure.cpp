#include "ui/document/mesh_failure.h"

#include <algorithm>

namespace fm::ui {

namespace {
constexpr int kMaxIssuesShown = 8;
}  // namespace

QStringList domainErrorLines(const std::vector<DomainIssue>& issues, int idBase) {
  QStringList lines;
  int errors = 0;
  for (const DomainIssue& issue : issues) {
    if (issue.severity != DomainIssue::Severity::Error) continue;
    if (++errors <= kMaxIssuesShown) lines << QString::fromStdString(issue.message(idBase));
  }
  if (errors > kMaxIssuesShown)
    lines << MeshFailure::tr("\u2026 and %1 more").arg(errors - kMaxIssuesShown);
  return lines;
}

MeshFailure MeshFailure::describe(const MeshResult& result, int idBase) {
  switch (result.status) {
    case MeshResult::Status::InvalidDomain: {
      const int errors =
          static_cast<int>(std::count_if(result.issues.begin(), result.issues.end(),
                                         [](const DomainIssue& issue) { return issue.isError(); }));
      const QStringList lines = domainErrorLines(result.issues, idBase);
      return {tr("Cannot mesh"),
              (errors == 1
                   ? tr("The domain has a problem to fix before it can be meshed:")
                   : tr("The domain has %1 problems to fix before it can be meshed:").arg(errors)) +
                  "\n\u2022 " + lines.join("\n\u2022 ")};
    }
    case MeshResult::Status::Failed: {
      if (!result.error) return {tr("Meshing failed"), tr("The mesher stopped.")};
      return {tr("Meshing failed"), tr("The mesher stopped near (%1, %2): %3")
                                        .arg(result.error->where.x(), 0, 'g', 6)
                                        .arg(result.error->where.y(), 0, 'g', 6)
                                        .arg(QString::fromStdString(result.error->message))};
    }
    case MeshResult::Status::Cancelled:
      return {tr("Meshing cancelled"), tr("Meshing was cancelled.")};
    case MeshResult::Status::Ok:
      break;
  }
  return {};
}

}  // namespace fm::ui
