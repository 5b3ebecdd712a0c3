#include "core/io/vtu_format.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/io/format_error.h"
#include "core/io/text_io.h"
#include "core/quality/triangle_quality.h"

namespace fm {

namespace {

static_assert(std::endian::native == std::endian::little, "the .vtu writer writes LittleEndian");

// One appended array: its XML element and its bytes, which follow a 64-bit length.
class AppendedData {
 public:
  template <typename T>
  void add(std::string& xml, const char* type, const char* name, int components,
           const std::vector<T>& values) {
    xml += "<DataArray type=\"";
    xml += type;
    xml += "\" Name=\"";
    xml += name;
    xml += "\"";
    if (components > 1) xml += " NumberOfComponents=\"" + std::to_string(components) + "\"";
    xml += " format=\"appended\" offset=\"" + std::to_string(bytes_.size()) + "\"/>\n";
    const std::uint64_t size = values.size() * sizeof(T);
    append(&size, sizeof size);
    append(values.data(), size);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void append(const void* data, size_t size) {
    const size_t at = bytes_.size();
    bytes_.resize(at + size);
    if (size > 0) std::memcpy(bytes_.data() + at, data, size);
  }
  std::string bytes_;
};

}  // namespace

std::string vtuDocument(const TriMesh& mesh) {
  const size_t np = mesh.points.size(), nt = mesh.triangles.size();
  std::vector<double> points(3 * np, 0.0);
  for (size_t i = 0; i < np; ++i) {
    points[3 * i] = mesh.points[i].x();
    points[3 * i + 1] = mesh.points[i].y();
  }
  std::vector<std::int64_t> connectivity(3 * nt), offsets(nt);
  std::vector<std::uint8_t> types(nt, 5);  // VTK_TRIANGLE
  std::vector<double> rho(nt), minAngle(nt);
  std::vector<std::int32_t> tags(nt, 0);
  const bool hasTags = mesh.tags.size() == nt;
  for (size_t t = 0; t < nt; ++t) {
    const Triangle& tri = mesh.triangles[t];
    for (size_t c = 0; c < 3; ++c) connectivity[3 * t + c] = tri[c];
    offsets[t] = static_cast<std::int64_t>(3 * (t + 1));
    const Vec2& a = mesh.point(tri[0]);
    const Vec2& b = mesh.point(tri[1]);
    const Vec2& c = mesh.point(tri[2]);
    rho[t] = radiusRatio(a, b, c);
    minAngle[t] = minAngleDegrees(a, b, c);
    if (hasTags) tags[t] = mesh.tags[t];
  }

  AppendedData data;
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"" +
      std::to_string(np) + "\" NumberOfCells=\"" + std::to_string(nt) + "\">\n" +
      "<CellData Scalars=\"radius_ratio\">\n";
  data.add(xml, "Float64", "radius_ratio", 1, rho);
  data.add(xml, "Float64", "min_angle", 1, minAngle);
  data.add(xml, "Int32", "tag", 1, tags);
  xml += "</CellData>\n<Points>\n";
  data.add(xml, "Float64", "Points", 3, points);
  xml += "</Points>\n<Cells>\n";
  data.add(xml, "Int64", "connectivity", 1, connectivity);
  data.add(xml, "Int64", "offsets", 1, offsets);
  data.add(xml, "UInt8", "types", 1, types);
  xml += "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
  xml += data.bytes();
  xml += "\n</AppendedData>\n</VTKFile>\n";
  return xml;
}

void writeVtu(const std::string& path, const TriMesh& mesh) {
  if (mesh.numTriangles() == 0) throw FormatError(path, 0, "there is no mesh to write");
  saveAtomically(path, vtuDocument(mesh));
}

}  // namespace fm
