#include "core/io/vtu_format.h"

#include <bit>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/io/format_error.h"
#include "core/io/text_io.h"
#include "core/quality/triangle_quality.h"

namespace fm {

namespace {

static_assert(std::endian::native == std::endian::little, "the .vtu writer writes LittleEndian");

// One appended array: its XML element, and how to write its values, which follow a 64-bit
// length in the appended data.
struct AppendedArray {
  const char* type;
  const char* name;
  int components;
  size_t count;                                            // values
  size_t valueSize;                                        // bytes per value
  std::function<void(TextWriter&, size_t, size_t)> write;  // values [begin, end)
};

template <typename T, typename Value>
AppendedArray array(const char* type, const char* name, int components, size_t count, Value value) {
  return {
      type, name, components, count, sizeof(T), [value](TextWriter& out, size_t begin, size_t end) {
        out.reserve((end - begin) * sizeof(T));
        for (size_t i = begin; i < end; ++i) out.bytes(static_cast<T>(value(i)));
      }};
}

TextPieces vtuPieces(const TriMesh& mesh, int threads) {
  const size_t np = mesh.points.size(), nt = mesh.triangles.size();
  const bool hasTags = mesh.tags.size() == nt;
  auto corner = [&](size_t t, size_t c) -> const Vec2& { return mesh.point(mesh.triangles[t][c]); };
  const std::vector<AppendedArray> cellData = {
      array<double>(
          "Float64", "radius_ratio", 1, nt,
          [&](size_t t) { return radiusRatio(corner(t, 0), corner(t, 1), corner(t, 2)); }),
      array<double>(
          "Float64", "min_angle", 1, nt,
          [&](size_t t) { return minAngleDegrees(corner(t, 0), corner(t, 1), corner(t, 2)); }),
      array<std::int32_t>("Int32", "tag", 1, nt,
                          [&](size_t t) { return hasTags ? mesh.tags[t] : 0; })};
  const std::vector<AppendedArray> points = {array<double>(
      "Float64", "Points", 3, 3 * np,
      [&](size_t i) { return i % 3 == 2 ? 0.0 : mesh.points[i / 3][static_cast<int>(i % 3)]; })};
  const std::vector<AppendedArray> cells = {
      array<std::int64_t>("Int64", "connectivity", 1, 3 * nt,
                          [&](size_t i) { return mesh.triangles[i / 3][i % 3]; }),
      array<std::int64_t>("Int64", "offsets", 1, nt, [](size_t t) { return 3 * (t + 1); }),
      array<std::uint8_t>("UInt8", "types", 1, nt, [](size_t) { return 5; })};  // VTK_TRIANGLE

  TextPieces file(threads);
  size_t offset = 0;
  auto declare = [&](const std::vector<AppendedArray>& arrays) {
    for (const AppendedArray& a : arrays) {
      file.out() << "<DataArray type=\"" << a.type << "\" Name=\"" << a.name << "\"";
      if (a.components > 1) file.out() << " NumberOfComponents=\"" << a.components << "\"";
      file.out() << " format=\"appended\" offset=\"" << offset << "\"/>\n";
      offset += sizeof(std::uint64_t) + a.count * a.valueSize;
    }
  };
  file.out() << "<?xml version=\"1.0\"?>\n"
                "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
                "header_type=\"UInt64\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
             << np << "\" NumberOfCells=\"" << nt << "\">\n"
             << "<CellData Scalars=\"radius_ratio\">\n";
  declare(cellData);
  file.out() << "</CellData>\n<Points>\n";
  declare(points);
  file.out() << "</Points>\n<Cells>\n";
  declare(cells);
  file.out() << "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
  for (const auto* arrays : {&cellData, &points, &cells}) {
    for (const AppendedArray& a : *arrays) {
      file.out().bytes(static_cast<std::uint64_t>(a.count * a.valueSize));
      file.formatEach(a.count, a.write);
    }
  }
  file.out() << "\n</AppendedData>\n</VTKFile>\n";
  return file;
}

}  // namespace

std::string vtuDocument(const TriMesh& mesh) {
  const TextPieces file = vtuPieces(mesh, 1);
  std::string document;
  document.reserve(file.size());
  file.forEach([&](std::string_view piece) { document += piece; });
  return document;
}

void writeVtu(const std::string& path, const TriMesh& mesh, int threads) {
  if (mesh.numTriangles() == 0) throw FormatError(path, 0, "there is no mesh to write");
  vtuPieces(mesh, threads).save(path);
}

}  // namespace fm
