// Hostile files for every reader: counts far beyond the file (10^12, or 2e9 with three lines),
// negative and missing indices, NaN and infinity, duplicate ids and a line longer than the
// readers take. Each is a FormatError naming the file and the line, found without allocating
// what the file claims.
#include <sys/resource.h>

#include <QTest>

#include "core/io/file_io.h"
#include "core/io/text_io.h"
#include "test_io_support.h"

using namespace fm;
using namespace fm::test;

namespace {

// The process's peak resident size so far, in MiB.
long peakMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;
}

const char* kSquareNode = "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n";

std::string square(const std::string& segments) {
  return std::string("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n") + segments + "0\n";
}

std::string msh22(const std::string& nodes, const std::string& elements) {
  return "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" + nodes + "$EndNodes\n$Elements\n" +
         elements + "$EndElements\n";
}

std::string msh41(const std::string& nodes) {
  return "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n" + nodes +
         "$EndNodes\n$Elements\n1 1 1 1\n2 1 2 1\n1 1 2 3\n$EndElements\n";
}

std::string project(const std::string& vertices, const std::string& segments) {
  return "{\n  \"format\": \"frontmesh-project\",\n  \"version\": 1,\n  \"domain\": {\n"
         "    \"vertices\": [\n" +
         vertices + "\n    ],\n    \"segments\": [\n" + segments +
         "\n    ],\n    \"holes\": [],\n    \"regions\": []\n  }\n}\n";
}

const char* kProjectVertices =
    "      {\"x\": 0, \"y\": 0},\n      {\"x\": 1, \"y\": 0},\n      {\"x\": 0, \"y\": 1}";

}  // namespace

class TestIoHostile : public QObject {
  Q_OBJECT

 private slots:
  void hostileFilesAreLocatedErrors_data() {
    QTest::addColumn<QString>("name");  // the file's name: its extension picks the reader
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("line");  // the line the error must name
    const std::string segments = "4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n";
    auto row = [](const char* tag, const char* name, const std::string& text, int line) {
      QTest::newRow(tag) << name << QString::fromStdString(text) << line;
    };
    row("poly 10^12 vertices", "a.poly", "1000000000000 2 0 0\n1 0 0\n", 1);
    row("poly 2e9 vertices", "a.poly", "2000000000 2 0 0\n1 0 0\n2 1 0\n3 0 1\n", 4);
    row("poly 2e9 segments", "a.poly", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n2000000000 0\n1 1 2\n", 6);
    row("poly negative index", "a.poly", square("4 0\n1 1 2\n2 2 -3\n3 3 4\n4 4 1\n"), 8);
    row("poly missing index", "a.poly", square("4 0\n1 1 2\n2 2\n3 3 4\n4 4 1\n"), 8);
    row("poly index past the end", "a.poly", square("4 0\n1 1 2\n2 2 5\n3 3 4\n4 4 1\n"), 8);
    row("poly NaN", "a.poly", "3 2 0 0\n1 0 0\n2 nan 0\n3 0 1\n", 3);
    row("poly infinity", "a.poly", "3 2 0 0\n1 0 0\n2 1 -inf\n3 0 1\n", 3);
    row("poly overflow", "a.poly", "3 2 0 0\n1 0 0\n2 1 1e999\n3 0 1\n", 3);
    row("poly duplicate vertex id", "a.poly", "3 2 0 0\n1 0 0\n1 1 0\n3 0 1\n", 3);
    row("poly duplicate segment id", "a.poly", square("4 0\n1 1 2\n1 2 3\n3 3 4\n4 4 1\n"), 8);
    row("poly 10^12 regions", "a.poly", square(segments) + "1000000000000\n", 12);
    row("poly 10^12 holes", "a.poly",
        square(segments).substr(0, square(segments).size() - 2) + "1000000000000\n", 11);
    row("node 10^12 vertices", "a.node", "1000000000000 2 0 0\n", 1);
    row("node NaN", "a.node", "2 2 0 0\n1 0 0\n2 0 NaN\n", 3);
    row("node duplicate id", "a.node", "2 2 0 0\n1 0 0\n1 0 1\n", 3);
    row("ele 10^12 triangles", "strip.ele", "1000000000000 3 0\n", 1);
    row("ele 2e9 triangles", "strip.ele", "2000000000 3 0\n1 1 2 3\n", 2);
    row("ele negative index", "strip.ele", "2 3 0\n1 1 2 3\n2 1 -3 4\n", 3);
    row("ele missing index", "strip.ele", "2 3 0\n1 1 2 3\n2 1 3\n", 3);
    row("ele duplicate id", "strip.ele", "2 3 0\n1 1 2 3\n1 1 3 4\n", 3);
    row("msh2 10^12 nodes", "a.msh", msh22("1000000000000\n", "0\n"), 5);
    row("msh2 2e9 nodes", "a.msh", msh22("2000000000\n1 0 0 0\n", "0\n"), 7);
    row("msh2 NaN", "a.msh", msh22("2\n1 0 0 0\n2 nan 0 0\n", "0\n"), 7);
    row("msh2 duplicate node", "a.msh", msh22("2\n1 0 0 0\n1 1 0 0\n", "0\n"), 7);
    row("msh2 missing node", "a.msh",
        msh22("3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n", "1\n1 2 2 0 1 1 2 9\n"), 12);
    row("msh2 negative node", "a.msh",
        msh22("3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n", "1\n1 2 2 0 1 1 -2 3\n"), 12);
    row("msh2 short element", "a.msh",
        msh22("3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n", "1\n1 2 2 0 1 1 2\n"), 12);
    row("msh2 10^12 elements", "a.msh", msh22("3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n", "1000000000000\n"),
        11);
    row("msh4 10^12 nodes", "a.msh", msh41("1 1000000000000 1 1000000000000\n"), 5);
    row("msh4 inf", "a.msh", msh41("1 3 1 3\n2 1 0 3\n1\n2\n3\n0 0 0\ninf 0 0\n0 1 0\n"), 11);
    row("fmproj 1e999", "a.fmproj",
        project("      {\"x\": 0, \"y\": 0},\n      {\"x\": 1e999, \"y\": 0}", "      [0, 1]"), 7);
    row("fmproj negative index", "a.fmproj",
        project(kProjectVertices, "      [0, 1],\n      [1, -2],\n      [2, 0]"), 11);
    row("fmproj missing index", "a.fmproj",
        project(kProjectVertices, "      [0, 1],\n      [1],\n      [2, 0]"), 11);
    row("fmproj index past the end", "a.fmproj",
        project(kProjectVertices, "      [0, 1],\n      [1, 3],\n      [2, 0]"), 11);
  }

  void hostileFilesAreLocatedErrors() {
    QFETCH(QString, name);
    QFETCH(QString, text);
    QFETCH(int, line);
    QTemporaryDir dir;
    const std::string path = dir.filePath(name).toStdString();
    writeText(path, text.toStdString());
    writeText(dir.filePath("strip.node").toStdString(), kSquareNode);  // for the .ele files
    const long before = peakMiB();
    try {
      readFile(path);
      QFAIL("read without an error");
    } catch (const FormatError& e) {
      QCOMPARE(e.file(), path);
      QVERIFY2(e.line() == line, e.what());
    }
    QVERIFY2(peakMiB() - before < 64, "the reader allocated what the file claims");
  }

  // A line longer than kMaxLineBytes is refused while it is read, in every format: memory stays
  // bounded by the limit, not by the file.
  void anEnormousLineIsRefused_data() {
    QTest::addColumn<QString>("name");
    for (const char* name : {"a.poly", "a.node", "strip.ele", "a.msh", "a.fmproj"})
      QTest::newRow(name) << name;
  }
  void anEnormousLineIsRefused() {
    QFETCH(QString, name);
    QTemporaryDir dir;
    const std::string path = dir.filePath(name).toStdString();
    {
      std::ofstream out(path, std::ios::binary);
      out << (name.endsWith(".fmproj") ? "{\n" : "# a comment\n");
      const std::string block(1 << 20, '7');
      for (size_t mib = 0; mib < 8 * (kMaxLineBytes >> 20); ++mib) out << block;
      out << "\n";
    }
    writeText(dir.filePath("strip.node").toStdString(), kSquareNode);
    const long before = peakMiB();
    try {
      readFile(path);
      QFAIL("read without an error");
    } catch (const FormatError& e) {
      QCOMPARE(e.file(), path);
      QCOMPARE(e.line(), 2);
    }
    // The line is 8 times the limit: the reader held a few times the limit at most.
    QVERIFY2(peakMiB() - before < 6 * static_cast<long>(kMaxLineBytes >> 20),
             qPrintable(QString("the reader's peak grew by %1 MiB").arg(peakMiB() - before)));
    QFile::remove(QString::fromStdString(path));
  }

  // A long line within the limit is read as any other.
  void aLongLineWithinTheLimitIsRead() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("a.node").toStdString();
    writeText(path, "3 2 0 0\n1 0 0" + std::string(1 << 20, ' ') + "\n2 1 0\n3 0 1\n");
    QCOMPARE(static_cast<int>(readFile(path).domain.vertices.size()), 3);
  }
};

QTEST_APPLESS_MAIN(TestIoHostile)
#include "test_io_hostile.moc"
