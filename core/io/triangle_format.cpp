#include "core/io/triangle_format.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "core/io/format_error.h"
#include "core/io/mesh_assembly.h"
#include "core/io/text_io.h"

namespace fm {

namespace {

constexpr int kMaxInt = std::numeric_limits<int>::max();

// Reads the header line "<count> [<dimension>] [<attributes>] [<markers>]" and the point lines
// that follow it.
NodeList readNodeSection(TextReader& in, std::string_view what) {
  in.expectTokens(1, 4, std::string(what) + " header");
  const int count = in.count(0, "vertex count");
  if (in.size() > 1 && in.integer(1, "dimension", 0, kMaxInt) != 2)
    in.fail("dimension must be 2, found " + std::string(in.token(1)));
  const int attributes = in.size() > 2 ? in.count(2, "attribute count") : 0;
  const int markers = in.size() > 3 ? static_cast<int>(in.integer(3, "marker flag", 0, 1)) : 0;
  const size_t fields = 3 + static_cast<size_t>(attributes) + static_cast<size_t>(markers);

  NodeList list;
  for (int k = 0; k < count; ++k) {
    in.requireWith(
        [&] { return "vertex " + std::to_string(k + 1) + " of " + std::to_string(count); });
    in.expectTokens(fields, fields, "vertex line");
    const long long number = in.integer(0, "vertex number", kMaxInt * -1LL, kMaxInt);
    if (k == 0) {
      if (number != 0 && number != 1)
        in.fail("the first vertex is numbered " + std::to_string(number) + "; expected 0 or 1");
      list.firstIndex = static_cast<int>(number);
    } else if (number != list.firstIndex + k) {
      in.fail("vertex number " + std::to_string(number) + " out of sequence; expected " +
              std::to_string(list.firstIndex + k));
    }
    DomainVertex v;
    v.position = Vec2(in.real(1, "x"), in.real(2, "y"));
    if (attributes > 0) {
      v.targetSize = in.real(3, "target size (attribute 1)");
      if (v.targetSize < 0) in.fail("target size (attribute 1) is negative");
      for (int a = 1; a < attributes; ++a) in.real(3 + static_cast<size_t>(a), "attribute");
    }
    if (markers)
      v.marker = static_cast<int>(in.integer(fields - 1, "vertex marker", -kMaxInt, kMaxInt));
    list.vertices.push_back(v);
  }
  return list;
}

// The number that starts an item's line (segment, hole, region, triangle): the first one 0 or 1,
// the others in sequence from it, so a repeated or skipped id is an error, as for vertices.
void readItemNumber(const TextReader& in, std::string_view what, int k, int& first) {
  const long long number = in.integer(0, std::string(what) + " number", -kMaxInt, kMaxInt);
  if (k == 0) {
    if (number != 0 && number != 1)
      in.fail("the first " + std::string(what) + " is numbered " + std::to_string(number) +
              "; expected 0 or 1");
    first = static_cast<int>(number);
  } else if (number != static_cast<long long>(first) + k) {
    in.fail(std::string(what) + " number " + std::to_string(number) +
            " out of sequence; expected " + std::to_string(first + k) +
            " (each id once, in order)");
  }
}

int readIndex(const TextReader& in, size_t token, std::string_view what, const NodeList& nodes) {
  const int n = static_cast<int>(nodes.vertices.size());
  if (n == 0) in.fail(std::string(what) + ": there are no vertices to refer to");
  const long long index =
      in.integer(token, what, nodes.firstIndex, static_cast<long long>(nodes.firstIndex) + n - 1);
  return static_cast<int>(index - nodes.firstIndex);
}

struct PolyContents {
  Domain domain;
  int firstIndex = 0;
  bool verticesFromNode = false;
  std::vector<int> segmentLines;
};

PolyContents readPolyContents(const std::string& path) {
  TextReader in(path, TextReader::Comments::Hash);
  PolyContents poly;
  in.require("the vertex section header");
  NodeList nodes = readNodeSection(in, "vertex section");
  if (nodes.vertices.empty()) {
    const std::string nodePath = withoutExtension(path) + ".node";
    if (!std::filesystem::exists(nodePath))
      in.fail("the vertex section is empty and there is no " +
              std::filesystem::path(nodePath).filename().string() + " to take vertices from");
    nodes = readNode(nodePath);
    poly.verticesFromNode = true;
  }
  poly.firstIndex = nodes.firstIndex;
  poly.domain.idBase = nodes.firstIndex;  // so validation messages number items as the file does

  in.require("the segment section header");
  in.expectTokens(1, 2, "segment section header");
  const int segments = in.count(0, "segment count");
  const int markers = in.size() > 1 ? static_cast<int>(in.integer(1, "marker flag", 0, 1)) : 0;
  const size_t fields = 3 + static_cast<size_t>(markers);
  int firstSegment = 0;
  for (int k = 0; k < segments; ++k) {
    in.requireWith(
        [&] { return "segment " + std::to_string(k + 1) + " of " + std::to_string(segments); });
    in.expectTokens(fields, fields, "segment line");
    readItemNumber(in, "segment", k, firstSegment);
    Segment s;
    s.a = readIndex(in, 1, "segment endpoint", nodes);
    s.b = readIndex(in, 2, "segment endpoint", nodes);
    if (markers) s.marker = static_cast<int>(in.integer(3, "segment marker", -kMaxInt, kMaxInt));
    poly.domain.segments.push_back(s);
    poly.segmentLines.push_back(in.lineNumber());
  }

  in.require("the hole section header");
  in.expectTokens(1, 1, "hole section header");
  const int holes = in.count(0, "hole count");
  int firstHole = 0;
  for (int k = 0; k < holes; ++k) {
    in.requireWith(
        [&] { return "hole " + std::to_string(k + 1) + " of " + std::to_string(holes); });
    in.expectTokens(3, 3, "hole line");
    readItemNumber(in, "hole", k, firstHole);
    poly.domain.holes.emplace_back(in.real(1, "hole x"), in.real(2, "hole y"));
  }

  if (in.next()) {
    in.expectTokens(1, 1, "region section header");
    const int regions = in.count(0, "region count");
    int firstRegion = 0;
    for (int k = 0; k < regions; ++k) {
      in.requireWith(
          [&] { return "region " + std::to_string(k + 1) + " of " + std::to_string(regions); });
      in.expectTokens(4, 5, "region line");
      readItemNumber(in, "region", k, firstRegion);
      Region r;
      r.point = Vec2(in.real(1, "region x"), in.real(2, "region y"));
      r.attribute = in.real(3, "region attribute");
      // Triangle ignores non-positive area constraints.
      const double area = in.size() > 4 ? in.real(4, "region maximum area") : -1.0;
      r.maxArea = area > 0 ? area : -1.0;
      poly.domain.regions.push_back(r);
    }
    if (in.next()) in.fail("unexpected text after the region section: " + quoted(in.line()));
  }
  poly.domain.vertices = std::move(nodes.vertices);
  return poly;
}

void writeNodeSection(TextPieces& file, const std::vector<DomainVertex>& vertices, int base) {
  bool withSize = false;
  for (const DomainVertex& v : vertices) withSize = withSize || v.targetSize > 0;
  file.out() << vertices.size() << " 2 " << (withSize ? 1 : 0) << " 1\n";
  file.formatEach(vertices.size(), [&](TextWriter& out, size_t begin, size_t end) {
    out.reserve((end - begin) * 56);
    for (size_t i = begin; i < end; ++i) {
      const DomainVertex& v = vertices[i];
      out << i + base << ' ' << v.position.x() << ' ' << v.position.y();
      if (withSize) out << ' ' << v.targetSize;
      out << ' ' << v.marker << '\n';
    }
  });
}

void writeSegmentsHolesRegions(TextWriter& out, const std::vector<Segment>& segments,
                               const std::vector<Vec2>& holes, const std::vector<Region>& regions,
                               int base) {
  out << "# segments\n" << segments.size() << " 1\n";
  for (size_t i = 0; i < segments.size(); ++i)
    out << i + base << ' ' << segments[i].a + base << ' ' << segments[i].b + base << ' '
        << segments[i].marker << '\n';
  out << "# holes\n" << holes.size() << '\n';
  for (size_t i = 0; i < holes.size(); ++i)
    out << i + base << ' ' << holes[i].x() << ' ' << holes[i].y() << '\n';
  out << "# regions: x y attribute maximum-area (-1: none)\n" << regions.size() << '\n';
  for (size_t i = 0; i < regions.size(); ++i)
    out << i + base << ' ' << regions[i].point.x() << ' ' << regions[i].point.y() << ' '
        << regions[i].attribute << ' ' << (regions[i].maxArea > 0 ? regions[i].maxArea : -1.0)
        << '\n';
}

// True when path is a .poly with its own vertices (a domain, not a mesh's companion).
bool isDomainPoly(const std::string& path) {
  if (!std::filesystem::exists(path)) return false;
  try {
    TextReader in(path, TextReader::Comments::Hash);
    return in.next() && in.count(0, "vertex count") > 0;
  } catch (const FormatError&) {
    return false;
  }
}

}  // namespace

NodeList readNode(const std::string& path) {
  TextReader in(path, TextReader::Comments::Hash);
  in.require("the node header");
  NodeList nodes = readNodeSection(in, "node list");
  if (in.next()) in.fail("unexpected text after the last vertex: " + quoted(in.line()));
  return nodes;
}

Domain readPoly(const std::string& path) {
  return readPolyContents(path).domain;
}

TriangleMesh readTriangleMesh(const std::string& path) {
  const std::string base = withoutExtension(path);
  const std::string elePath = base + ".ele", nodePath = base + ".node", polyPath = base + ".poly";
  const NodeList nodes = readNode(nodePath);

  ElementLists lists;
  for (const DomainVertex& v : nodes.vertices) lists.points.push_back(v.position);

  TextReader in(elePath, TextReader::Comments::Hash);
  in.require("the triangle header");
  in.expectTokens(1, 3, "triangle header");
  const int count = in.count(0, "triangle count");
  const int corners = in.size() > 1 ? in.count(1, "nodes per triangle") : 3;
  if (corners != 3)
    in.fail("only 3-node triangles are supported, found " + std::to_string(corners) +
            " nodes per triangle");
  const int attributes = in.size() > 2 ? in.count(2, "attribute count") : 0;
  const size_t fields = 4 + static_cast<size_t>(attributes);
  int firstTriangle = 0;
  for (int k = 0; k < count; ++k) {
    in.requireWith(
        [&] { return "triangle " + std::to_string(k + 1) + " of " + std::to_string(count); });
    in.expectTokens(fields, fields, "triangle line");
    readItemNumber(in, "triangle", k, firstTriangle);
    Triangle t;
    for (size_t c = 0; c < 3; ++c) t[c] = readIndex(in, c + 1, "triangle corner", nodes);
    int tag = 0;
    if (attributes > 0) {
      const double value = in.real(4, "triangle tag (attribute 1)");
      if (value != std::floor(value) || std::abs(value) > kMaxInt)
        in.fail("triangle tag (attribute 1) " + quoted(in.token(4)) + " is not an integer");
      tag = static_cast<int>(value);
      for (int a = 1; a < attributes; ++a) in.real(4 + static_cast<size_t>(a), "attribute");
    }
    lists.triangles.push_back(t);
    lists.triangleTags.push_back(tag);
    lists.triangleLines.push_back(in.lineNumber());
  }
  if (in.next()) in.fail("unexpected text after the last triangle: " + quoted(in.line()));

  TriangleMesh result;
  if (std::filesystem::exists(polyPath) && !isDomainPoly(polyPath)) {
    PolyContents poly = readPolyContents(polyPath);
    lists.segments = std::move(poly.domain.segments);
    lists.segmentLines = std::move(poly.segmentLines);
    lists.segmentsPath = polyPath;
    result.holes = std::move(poly.domain.holes);
    result.regions = std::move(poly.domain.regions);
  }
  result.mesh = assembleMesh(lists, elePath);
  return result;
}

void writePoly(const std::string& path, const Domain& domain) {
  TextPieces file;
  file.out()
      << "# FrontMesh domain: vertices (x y [target-size] marker), segments, holes, regions\n";
  const int base = domain.idBase == 0 ? 0 : 1;
  writeNodeSection(file, domain.vertices, base);
  writeSegmentsHolesRegions(file.out(), domain.segments, domain.holes, domain.regions, base);
  file.save(path);
}

void writeNode(const std::string& path, const Domain& domain) {
  TextPieces file;
  file.out() << "# FrontMesh vertices: x y [target-size] marker\n";
  writeNodeSection(file, domain.vertices, domain.idBase == 0 ? 0 : 1);
  file.save(path);
}

void writeTriangleMesh(const std::string& path, const TriMesh& mesh, const std::vector<Vec2>& holes,
                       const std::vector<Region>& regions, int threads) {
  const std::string base = withoutExtension(path);
  const std::string polyPath = base + ".poly";
  const bool withPoly = !mesh.segments.empty();
  if (withPoly && isDomainPoly(polyPath))
    throw FormatError(polyPath, 0,
                      "holds a domain; writing the mesh's segments there would replace it "
                      "(choose another name for the mesh)");

  // A point's marker is that of a segment through it, as Triangle marks boundary vertices.
  std::vector<DomainVertex> vertices(mesh.points.size());
  for (size_t i = 0; i < mesh.points.size(); ++i) vertices[i].position = mesh.points[i];
  for (const Segment& s : mesh.segments)
    for (int v : {s.a, s.b})
      if (vertices[static_cast<size_t>(v)].marker == 0)
        vertices[static_cast<size_t>(v)].marker = s.marker;

  TextPieces node(threads);
  node.out() << "# FrontMesh mesh vertices: x y marker\n";
  writeNodeSection(node, vertices, 1);

  bool withTags = false;
  auto tagOf = [&](size_t t) { return t < mesh.tags.size() ? mesh.tags[t] : 0; };
  for (size_t t = 0; t < mesh.triangles.size(); ++t) withTags = withTags || tagOf(t) != 0;
  TextPieces ele(threads);
  ele.out() << "# FrontMesh triangles (counter-clockwise)" << (withTags ? ": corners tag\n" : "\n");
  ele.out() << mesh.triangles.size() << " 3 " << (withTags ? 1 : 0) << '\n';
  ele.formatEach(mesh.triangles.size(), [&](TextWriter& out, size_t begin, size_t end) {
    out.reserve((end - begin) * 40);
    for (size_t t = begin; t < end; ++t) {
      const Triangle& tri = mesh.triangles[t];
      out << t + 1 << ' ' << tri[0] + 1 << ' ' << tri[1] + 1 << ' ' << tri[2] + 1;
      if (withTags) out << ' ' << tagOf(t);
      out << '\n';
    }
  });

  node.save(base + ".node");
  ele.save(base + ".ele");
  if (withPoly) {
    TextWriter poly;
    poly << "# FrontMesh mesh segments; the vertices are in "
         << std::filesystem::path(base + ".node").filename().string() << "\n0 2 0 1\n";
    writeSegmentsHolesRegions(poly, mesh.segments, holes, regions, 1);
    poly.save(polyPath);
  }
}

}  // namespace fm
