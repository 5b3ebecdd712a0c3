#pragma once

// Finding the input files of the tests. Header-only.
#include <QDir>
#include <QStringList>

namespace fm::test {

// The .poly files of a folder, as paths, in name order.
inline QStringList polyFiles(const QString& dir) {
  QStringList paths;
  for (const QString& name : QDir(dir).entryList({"*.poly"}, QDir::Files))
    paths << dir + "/" + name;
  return paths;
}

}  // namespace fm::test
