#pragma once

// Runs frontmesh-cli (the path CMake passes as FRONTMESH_CLI) and collects what it printed, for
// the suites that test the command line as a user meets it.
#include <QProcess>
#include <QString>
#include <QStringList>

namespace fm::test {

struct CliRun {
  int exitCode = -1;  // -1 when the process crashed or did not finish
  QString out, err;
};

inline CliRun runCli(const QStringList& args, int timeoutMs = 120000) {
  QProcess process;
  process.start(FRONTMESH_CLI, args);
  const bool finished = process.waitForFinished(timeoutMs);
  const bool normal = finished && process.exitStatus() == QProcess::NormalExit;
  return {normal ? process.exitCode() : -1, QString::fromUtf8(process.readAllStandardOutput()),
          QString::fromUtf8(process.readAllStandardError())};
}

}  // namespace fm::test
