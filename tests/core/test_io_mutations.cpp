#include <QTest>
#include <filesystem>
#include <random>

#include "core/io/file_io.h"
#include "core/io/project_format.h"
#include "test_io_support.h"

using namespace fm;
using namespace fm::test;

// Random byte-level damage to every kind of file: a reader either reads the file or throws a
// FormatError, and never anything else (run under the asan preset to catch memory errors too).
class TestIoMutations : public QObject {
  Q_OBJECT

 private slots:
  void randomDamageIsReadOrRejected_data() {
    QTest::addColumn<QString>("file");
    for (const char* f : {"triangle/square_hole.poly", "triangle/split.node", "triangle/strip.ele",
                          "gmsh/tiny_22.msh", "gmsh/tiny_41.msh", "gmsh/square_hole_41.msh",
                          "gmsh/square_hole_boundary_22.msh", "project"})
      QTest::newRow(f) << f;
  }

  void randomDamageIsReadOrRejected() {
    QFETCH(QString, file);
    QTemporaryDir dir;
    std::string original;
    std::string name = std::filesystem::path(file.toStdString()).filename().string();
    if (file == "project") {
      name = "p.fmproj";
      Project p = readFile(dataPath("gmsh/tiny_22.msh"));
      p.domain.holes.push_back(Vec2(0.5, 0.25));
      p.options.size.sources.push_back({Vec2(0.5, 0.5), 0.1, 0.2});
      writeProject(dir.filePath("seed.fmproj").toStdString(), p);
      original = readText(dir.filePath("seed.fmproj").toStdString());
    } else {
      original = readText(dataPath(file.toStdString()));
    }
    // A mesh's .ele needs its .node next to it; a .poly with an empty vertex list, its .node.
    for (const char* companion : {"strip.node", "split.node"})
      std::filesystem::copy_file(dataPath(std::string("triangle/") + companion),
                                 dir.filePath(companion).toStdString(),
                                 std::filesystem::copy_options::overwrite_existing);
    const std::string target = dir.filePath(QString::fromStdString(name)).toStdString();
    std::mt19937 random(12345);
    const std::string alphabet = "0123456789 \n\t-+.eE#$\"{}[],:xnai";
    int read = 0, rejected = 0;
    for (int trial = 0; trial < 400; ++trial) {
      std::string text = original;
      const int edits = 1 + static_cast<int>(random() % 4);
      for (int e = 0; e < edits && !text.empty(); ++e) {
        const size_t at = random() % text.size();
        const char c = alphabet[random() % alphabet.size()];
        switch (random() % 4) {
          case 0:
            text[at] = c;
            break;
          case 1:
            text.insert(text.begin() + static_cast<long>(at), c);
            break;
          case 2:
            text.erase(at, 1 + random() % 8);
            break;
          default:
            text.insert(at, text.substr(random() % text.size(), random() % 12));  // repeat a bit
        }
      }
      writeText(target, text);
      try {
        readFile(target);
        ++read;
      } catch (const FormatError& e) {
        QVERIFY2(!e.file().empty(), e.what());
        ++rejected;
      } catch (const std::exception& e) {
        QFAIL(qPrintable(QString("trial %1: not a FormatError: %2").arg(trial).arg(e.what())));
      }
    }
    QVERIFY(rejected > 100);  // the mutations do damage
    qInfo("%d read, %d rejected", read, rejected);
  }
};

QTEST_APPLESS_MAIN(TestIoMutations)
#include "test_io_mutations.moc"
