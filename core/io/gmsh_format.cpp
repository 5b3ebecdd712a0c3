#include "core/io/gmsh_format.h"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <unordered_map>
#include <unordered_set>

#include "core/io/format_error.h"
#include "core/io/mesh_assembly.h"
#include "core/io/text_io.h"

namespace fm {

namespace {

constexpr long long kMaxInt = std::numeric_limits<int>::max();
constexpr long long kMaxTag = std::numeric_limits<long long>::max();

// Nodes of the element types we read; 0 for any other type.
int nodesOf(long long type) {
  switch (type) {
    case 15:
      return 1;
    case 1:
      return 2;
    case 2:
      return 3;
    default:
      return 0;
  }
}

int dimensionOf(long long type) {
  return type == 15 ? 0 : static_cast<int>(type);
}

std::string typeName(long long type) {
  switch (type) {
    case 3:
      return "3 (4-node quadrangle)";
    case 4:
      return "4 (tetrahedron)";
    case 5:
      return "5 (hexahedron)";
    case 6:
      return "6 (prism)";
    case 7:
      return "7 (pyramid)";
    case 8:
      return "8 (3-node second-order line)";
    case 9:
      return "9 (6-node second-order triangle)";
    case 10:
      return "10 (9-node quadrangle)";
    case 11:
      return "11 (10-node tetrahedron)";
    default:
      return std::to_string(type);
  }
}

class MshReader {
 public:
  explicit MshReader(const std::string& path) : in_(path, TextReader::Comments::None) {}
  MshContents read();

 private:
  void readFormat();
  void readPhysicalNames();
  void readEntities();
  void readNodes22();
  void readNodes41();
  void readElements22();
  void readElements41();
  void skipSection(const std::string& name);
  void requireData(const std::string& what);
  void expectEnd(const std::string& name);
  void addNode(long long tag, size_t firstCoordinate);
  int nodeAt(size_t token) const;
  void addElement(long long tag, long long type, int physical, size_t firstNode);
  void checkSupported(long long type) const;
  void sortNodes();
  void sortElements();

  TextReader in_;
  MshVersion version_ = MshVersion::V41;
  std::unordered_map<long long, int> nodeIndex_;
  std::map<std::pair<int, int>, int> entityPhysical_;
  bool haveEntities_ = false, haveNodes_ = false, haveElements_ = false;
  std::unordered_set<long long> elementTags_;
  ElementLists lists_;
  std::vector<long long> pointIds_, segmentIds_, triangleIds_;  // element tags, for the order
};

// Numbers the nodes in the order of their tags, so a mesh keeps its vertex order through a write
// and a read whatever the order of the blocks.
void MshReader::sortNodes() {
  std::vector<std::pair<long long, int>> order(nodeIndex_.begin(), nodeIndex_.end());
  std::sort(order.begin(), order.end());
  std::vector<Vec2> sorted(order.size());
  for (size_t rank = 0; rank < order.size(); ++rank) {
    sorted[rank] = lists_.points[static_cast<size_t>(order[rank].second)];
    nodeIndex_[order[rank].first] = static_cast<int>(rank);
  }
  lists_.points = std::move(sorted);
}

// Puts the elements of each kind in the order of their tags (a stable no-op for most files).
void MshReader::sortElements() {
  auto permutation = [](const std::vector<long long>& ids) {
    std::vector<size_t> order(ids.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t x, size_t y) { return ids[x] < ids[y]; });
    return order;
  };
  auto apply = [](auto& values, const std::vector<size_t>& order) {
    auto copy = values;
    for (size_t i = 0; i < order.size(); ++i) values[i] = copy[order[i]];
  };
  if (!std::is_sorted(pointIds_.begin(), pointIds_.end())) {
    const auto order = permutation(pointIds_);
    apply(lists_.markedPoints, order);
    apply(lists_.pointMarkers, order);
    apply(lists_.pointLines, order);
  }
  if (!std::is_sorted(segmentIds_.begin(), segmentIds_.end())) {
    const auto order = permutation(segmentIds_);
    apply(lists_.segments, order);
    apply(lists_.segmentLines, order);
  }
  if (!std::is_sorted(triangleIds_.begin(), triangleIds_.end())) {
    const auto order = permutation(triangleIds_);
    apply(lists_.triangles, order);
    apply(lists_.triangleTags, order);
    apply(lists_.triangleLines, order);
  }
}

void MshReader::expectEnd(const std::string& name) {
  in_.require("$End" + name);
  if (in_.size() != 1 || in_.token(0) != "$End" + name)
    in_.fail("expected $End" + name + ", found " + quoted(in_.line()));
}

// The next line, which must not be a section marker: a count that promises more lines than a
// section holds stops at its $End line.
void MshReader::requireData(const std::string& what) {
  in_.require(what);
  if (in_.token(0).front() == '$') in_.fail("expected " + what + ", found " + quoted(in_.token(0)));
}

void MshReader::skipSection(const std::string& name) {
  do {
    in_.require("$End" + name);
  } while (!(in_.size() == 1 && in_.token(0) == "$End" + name));
}

void MshReader::readFormat() {
  requireData("the version line");
  in_.expectTokens(3, 3, "version line");
  const std::string_view version = in_.token(0);
  if (version == "2.2" || version == "2.1" || version == "2.0" || version == "2") {
    version_ = MshVersion::V22;
  } else if (version == "4.1") {
    version_ = MshVersion::V41;
  } else {
    in_.fail("version " + quoted(version) +
             " is not supported; FrontMesh reads 2.2 and 4.1 (resave with gmsh -format msh41)");
  }
  const long long type = in_.integer(1, "file type", 0, 1);
  if (type == 1)
    in_.fail("binary .msh files are not supported; save as ASCII (gmsh option -bin off)");
  in_.integer(2, "data size", 1, 16);
  expectEnd("MeshFormat");
}

void MshReader::readPhysicalNames() {
  requireData("the number of physical names");
  in_.expectTokens(1, 1, "physical name count");
  const int count = in_.count(0, "physical name count");
  for (int k = 0; k < count; ++k) {
    requireData("physical name " + std::to_string(k + 1) + " of " + std::to_string(count));
    if (in_.size() < 3) in_.expectTokens(3, 3, "physical name");
    in_.integer(0, "physical dimension", 0, 3);
    in_.integer(1, "physical tag", -kMaxInt, kMaxInt);
    const std::string_view line = in_.line();
    const size_t open = line.find('"'), close = line.rfind('"');
    const auto nameStart = static_cast<size_t>(in_.token(2).data() - line.data());
    if (open != nameStart || close == open ||
        line.find_first_not_of(" \t\r", close + 1) != std::string_view::npos)
      in_.fail("physical name must be in double quotes, found " + quoted(line.substr(nameStart)));
  }
  expectEnd("PhysicalNames");
}

void MshReader::readEntities() {
  if (haveEntities_) in_.fail("a second $Entities section");
  haveEntities_ = true;
  requireData("the entity counts");
  in_.expectTokens(4, 4, "entity counts");
  std::array<int, 4> counts{};
  for (size_t d = 0; d < 4; ++d) counts[d] = in_.count(d, "entity count");
  for (int dim = 0; dim < 4; ++dim) {
    for (int k = 0; k < counts[static_cast<size_t>(dim)]; ++k) {
      requireData("entity " + std::to_string(k + 1) + " of dimension " + std::to_string(dim));
      // Points: tag x y z; others: tag and a bounding box.
      const size_t boxFields = dim == 0 ? 3 : 6;
      if (in_.size() < 2 + boxFields) in_.expectTokens(2 + boxFields, 2 + boxFields, "entity");
      const int tag = static_cast<int>(in_.integer(0, "entity tag", 1, kMaxInt));
      for (size_t i = 1; i <= boxFields; ++i) in_.real(i, "entity coordinate");
      size_t next = 1 + boxFields;
      const int physicals = in_.count(next, "physical tag count");
      if (in_.size() < next + 1 + static_cast<size_t>(physicals))
        in_.fail("entity lists " + std::to_string(physicals) + " physical tags but has fewer");
      int physical = 0;
      for (int p = 0; p < physicals; ++p) {
        const int value = static_cast<int>(
            in_.integer(next + 1 + static_cast<size_t>(p), "physical tag", -kMaxInt, kMaxInt));
        if (p == 0) physical = value;
      }
      next += 1 + static_cast<size_t>(physicals);
      size_t expected = next;
      if (dim > 0) {
        const int bounding = in_.count(next, "bounding entity count");
        expected = next + 1 + static_cast<size_t>(bounding);
        for (size_t i = next + 1; i < std::min(expected, in_.size()); ++i)
          in_.integer(i, "bounding entity tag", -kMaxInt, kMaxInt);
      }
      in_.expectTokens(expected, expected, "entity");
      if (!entityPhysical_.emplace(std::make_pair(dim, tag), physical).second)
        in_.fail("entity " + std::to_string(tag) + " of dimension " + std::to_string(dim) +
                 " is defined twice");
    }
  }
  expectEnd("Entities");
}

void MshReader::addNode(long long tag, size_t firstCoordinate) {
  const double x = in_.real(firstCoordinate, "x");
  const double y = in_.real(firstCoordinate + 1, "y");
  const double z = in_.real(firstCoordinate + 2, "z");
  if (z != 0)
    in_.fail("node " + std::to_string(tag) +
             " has z = " + std::string(in_.token(firstCoordinate + 2)) +
             "; only meshes in the plane z = 0 are read");
  if (!nodeIndex_.emplace(tag, static_cast<int>(lists_.points.size())).second)
    in_.fail("node " + std::to_string(tag) + " is defined twice");
  lists_.points.emplace_back(x, y);
}

void MshReader::readNodes22() {
  requireData("the node count");
  in_.expectTokens(1, 1, "node count");
  const int count = in_.count(0, "node count");
  for (int k = 0; k < count; ++k) {
    requireData("node " + std::to_string(k + 1) + " of " + std::to_string(count));
    in_.expectTokens(4, 4, "node line");
    addNode(in_.integer(0, "node tag", 1, kMaxTag), 1);
  }
  expectEnd("Nodes");
  sortNodes();
}

void MshReader::readNodes41() {
  requireData("the node section header");
  in_.expectTokens(4, 4, "node section header");
  const int headerLine = in_.lineNumber();
  const int blocks = in_.count(0, "node block count");
  const int total = in_.count(1, "node count");
  const long long minTag = in_.integer(2, "smallest node tag", 0, kMaxTag);
  const long long maxTag = in_.integer(3, "largest node tag", 0, kMaxTag);
  long long seen = 0;
  for (int b = 0; b < blocks; ++b) {
    requireData("node block " + std::to_string(b + 1) + " of " + std::to_string(blocks));
    in_.expectTokens(4, 4, "node block header");
    const int dim = static_cast<int>(in_.integer(0, "entity dimension", 0, 3));
    in_.integer(1, "entity tag", 1, kMaxInt);
    const bool parametric = in_.integer(2, "parametric flag", 0, 1) == 1;
    const int count = in_.count(3, "node count of the block");
    seen += count;
    if (seen > total)
      in_.fail("the blocks hold more nodes than the header's " + std::to_string(total));
    std::vector<long long> tags;
    for (int k = 0; k < count; ++k) {
      requireData("node tag " + std::to_string(k + 1) + " of " + std::to_string(count));
      in_.expectTokens(1, 1, "node tag line");
      tags.push_back(in_.integer(0, "node tag", std::max(1LL, minTag), maxTag));
    }
    const size_t fields = 3 + (parametric && dim > 0 && dim < 3 ? static_cast<size_t>(dim) : 0);
    for (int k = 0; k < count; ++k) {
      requireData("coordinates of node " + std::to_string(tags[static_cast<size_t>(k)]));
      in_.expectTokens(fields, fields, "node coordinate line");
      for (size_t i = 3; i < fields; ++i) in_.real(i, "parametric coordinate");
      addNode(tags[static_cast<size_t>(k)], 0);
    }
  }
  if (seen != total)
    throw FormatError(in_.path(), headerLine,
                      "the header announces " + std::to_string(total) + " nodes, the blocks hold " +
                          std::to_string(seen));
  expectEnd("Nodes");
  sortNodes();
}

int MshReader::nodeAt(size_t token) const {
  const long long tag = in_.integer(token, "node tag", 1, kMaxTag);
  const auto found = nodeIndex_.find(tag);
  if (found == nodeIndex_.end()) in_.fail("node " + std::to_string(tag) + " is not in $Nodes");
  return found->second;
}

void MshReader::checkSupported(long long type) const {
  if (nodesOf(type) == 0)
    in_.fail("element type " + typeName(type) +
             " is not supported; FrontMesh reads points (15), lines (1) and triangles (2)");
}

void MshReader::addElement(long long tag, long long type, int physical, size_t firstNode) {
  if (!elementTags_.insert(tag).second)
    in_.fail("element " + std::to_string(tag) + " is defined twice");
  const int n = nodesOf(type);
  std::array<int, 3> ids{};
  for (int i = 0; i < n; ++i)
    ids[static_cast<size_t>(i)] = nodeAt(firstNode + static_cast<size_t>(i));
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (ids[static_cast<size_t>(i)] == ids[static_cast<size_t>(j)])
        in_.fail("element " + std::to_string(tag) + " uses the same node twice");
  const int line = in_.lineNumber();
  if (type == 15) {
    lists_.markedPoints.push_back(ids[0]);
    lists_.pointMarkers.push_back(physical);
    lists_.pointLines.push_back(line);
    pointIds_.push_back(tag);
  } else if (type == 1) {
    lists_.segments.push_back({ids[0], ids[1], physical});
    lists_.segmentLines.push_back(line);
    segmentIds_.push_back(tag);
  } else {
    lists_.triangles.push_back({ids[0], ids[1], ids[2]});
    lists_.triangleTags.push_back(physical);
    lists_.triangleLines.push_back(line);
    triangleIds_.push_back(tag);
  }
}

void MshReader::readElements22() {
  requireData("the element count");
  in_.expectTokens(1, 1, "element count");
  const int count = in_.count(0, "element count");
  for (int k = 0; k < count; ++k) {
    requireData("element " + std::to_string(k + 1) + " of " + std::to_string(count));
    if (in_.size() < 3) in_.expectTokens(3, 3, "element line");
    const long long tag = in_.integer(0, "element tag", 1, kMaxTag);
    const long long type = in_.integer(1, "element type", 1, kMaxInt);
    checkSupported(type);
    const int tags = static_cast<int>(in_.integer(2, "element tag count", 0, 64));
    const size_t fields = 3 + static_cast<size_t>(tags) + static_cast<size_t>(nodesOf(type));
    in_.expectTokens(fields, fields, "element line");
    int physical = 0;
    for (int i = 0; i < tags; ++i) {
      const int value = static_cast<int>(
          in_.integer(3 + static_cast<size_t>(i), "element tag", -kMaxInt, kMaxInt));
      if (i == 0) physical = value;
    }
    addElement(tag, type, physical, 3 + static_cast<size_t>(tags));
  }
  expectEnd("Elements");
}

void MshReader::readElements41() {
  requireData("the element section header");
  in_.expectTokens(4, 4, "element section header");
  const int headerLine = in_.lineNumber();
  const int blocks = in_.count(0, "element block count");
  const int total = in_.count(1, "element count");
  const long long minTag = in_.integer(2, "smallest element tag", 0, kMaxTag);
  const long long maxTag = in_.integer(3, "largest element tag", 0, kMaxTag);
  long long seen = 0;
  for (int b = 0; b < blocks; ++b) {
    requireData("element block " + std::to_string(b + 1) + " of " + std::to_string(blocks));
    in_.expectTokens(4, 4, "element block header");
    const int dim = static_cast<int>(in_.integer(0, "entity dimension", 0, 3));
    const int entity = static_cast<int>(in_.integer(1, "entity tag", 1, kMaxInt));
    const long long type = in_.integer(2, "element type", 1, kMaxInt);
    checkSupported(type);
    if (dimensionOf(type) != dim)
      in_.fail("element type " + std::to_string(type) + " in an entity of dimension " +
               std::to_string(dim));
    const int count = in_.count(3, "element count of the block");
    seen += count;
    if (seen > total)
      in_.fail("the blocks hold more elements than the header's " + std::to_string(total));
    int physical = 0;
    if (haveEntities_) {
      const auto found = entityPhysical_.find({dim, entity});
      if (found == entityPhysical_.end())
        in_.fail("entity " + std::to_string(entity) + " of dimension " + std::to_string(dim) +
                 " is not in $Entities");
      physical = found->second;
    }
    const size_t fields = 1 + static_cast<size_t>(nodesOf(type));
    for (int k = 0; k < count; ++k) {
      requireData("element " + std::to_string(k + 1) + " of " + std::to_string(count) +
                  " in the block");
      in_.expectTokens(fields, fields, "element line");
      addElement(in_.integer(0, "element tag", std::max(1LL, minTag), maxTag), type, physical, 1);
    }
  }
  if (seen != total)
    throw FormatError(in_.path(), headerLine,
                      "the header announces " + std::to_string(total) +
                          " elements, the blocks hold " + std::to_string(seen));
  expectEnd("Elements");
}

MshContents MshReader::read() {
  in_.require("$MeshFormat");
  if (in_.size() != 1 || in_.token(0) != "$MeshFormat")
    in_.fail("expected $MeshFormat on the first line, found " + quoted(in_.line()));
  readFormat();
  while (in_.next()) {
    if (in_.size() != 1 || in_.token(0).front() != '$')
      in_.fail("expected a section header such as $Nodes, found " + quoted(in_.line()));
    const std::string name(in_.token(0).substr(1));
    if (name == "MeshFormat") in_.fail("a second $MeshFormat section");
    if (name.rfind("End", 0) == 0) in_.fail("unexpected " + quoted(in_.token(0)));
    if (name == "PhysicalNames") {
      readPhysicalNames();
    } else if (name == "Entities" && version_ == MshVersion::V41) {
      readEntities();
    } else if (name == "PartitionedEntities") {
      in_.fail("partitioned meshes are not supported; save the unpartitioned mesh");
    } else if (name == "Nodes") {
      if (haveNodes_) in_.fail("a second $Nodes section");
      haveNodes_ = true;
      version_ == MshVersion::V22 ? readNodes22() : readNodes41();
    } else if (name == "Elements") {
      if (!haveNodes_) in_.fail("$Elements before $Nodes");
      if (haveElements_) in_.fail("a second $Elements section");
      haveElements_ = true;
      version_ == MshVersion::V22 ? readElements22() : readElements41();
    } else {
      skipSection(name);
    }
  }
  if (!haveNodes_) in_.fail("no $Nodes section");
  if (!haveElements_) in_.fail("no $Elements section");
  if (lists_.triangles.empty() && lists_.segments.empty() && lists_.markedPoints.empty())
    in_.fail("no points, lines or triangles to read");

  sortElements();
  MshContents contents;
  contents.version = version_;
  if (!lists_.triangles.empty()) {
    TriMesh mesh = assembleMesh(lists_, in_.path());
    contents.domain = boundaryDomain(mesh, lists_.markedPoints, lists_.pointMarkers);
    contents.mesh = std::move(mesh);
    return contents;
  }
  // A domain: the nodes its lines and points use, in file order.
  Domain& domain = contents.domain;
  std::vector<int> vertexOf(lists_.points.size(), -1);
  std::vector<int> marker(lists_.points.size(), 0);
  for (size_t i = 0; i < lists_.markedPoints.size(); ++i) {
    marker[static_cast<size_t>(lists_.markedPoints[i])] = lists_.pointMarkers[i];
    vertexOf[static_cast<size_t>(lists_.markedPoints[i])] = 0;
  }
  for (const Segment& s : lists_.segments)
    vertexOf[static_cast<size_t>(s.a)] = vertexOf[static_cast<size_t>(s.b)] = 0;
  for (size_t v = 0; v < lists_.points.size(); ++v)
    if (vertexOf[v] == 0) vertexOf[v] = domain.addVertex(lists_.points[v], 0.0, marker[v]);
  dropRepeatedSegments(lists_.segments);
  for (const Segment& s : lists_.segments)
    domain.addSegment(vertexOf[static_cast<size_t>(s.a)], vertexOf[static_cast<size_t>(s.b)],
                      s.marker);
  return contents;
}

// What a writer puts in a file: nodes, point elements, lines and triangles, each element with a
// physical value (0: none).
struct MshModel {
  const std::vector<Vec2>* positions;
  std::vector<std::pair<int, int>> points;  // vertex, marker
  const std::vector<Segment>* segments;
  const std::vector<Triangle>* triangles;
  std::vector<int> tags;  // one per triangle
};

// The distinct physical values of one dimension, each given an entity tag 1, 2, ...
struct EntityTable {
  std::vector<int> values;
  explicit EntityTable(std::vector<int> all) : values(std::move(all)) {
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
  }
  int tagOf(int value) const {
    return static_cast<int>(std::lower_bound(values.begin(), values.end(), value) -
                            values.begin()) +
           1;
  }
};

void checkPhysical(const std::string& path, int value, const char* what) {
  if (value < 0)
    throw FormatError(path, 0,
                      std::string(what) + " " + std::to_string(value) +
                          " cannot be written: Gmsh physical tags are positive (0 means none)");
}

void writeBox(TextWriter& out, const std::vector<Vec2>& positions, const std::vector<int>& nodes) {
  BBox box;
  for (int v : nodes) box.extend(positions[static_cast<size_t>(v)]);
  if (box.empty()) box.extend(Vec2(0, 0));
  out << box.min.x() << ' ' << box.min.y() << " 0 " << box.max.x() << ' ' << box.max.y() << " 0";
}

void writePhysical(TextWriter& out, int value) {
  if (value != 0)
    out << " 1 " << value;
  else
    out << " 0";
}

// What a .msh file is written from: the model's arrays, by reference.
struct ModelView {
  const std::vector<Vec2>& positions;
  const std::vector<std::pair<int, int>>& points;
  const std::vector<Segment>& segments;
  const std::vector<Triangle>& triangles;
  const std::vector<int>& tags;
  size_t numElements() const { return points.size() + segments.size() + triangles.size(); }
};

void writeMsh22(TextWriter& out, const ModelView& model, const EntityTable& curves,
                const EntityTable& surfaces) {
  const size_t numNodes = model.positions.size();
  out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << numNodes << '\n';
  for (size_t v = 0; v < numNodes; ++v)
    out << v + 1 << ' ' << model.positions[v].x() << ' ' << model.positions[v].y() << " 0\n";
  out << "$EndNodes\n$Elements\n" << model.numElements() << '\n';
  size_t id = 0;
  for (size_t i = 0; i < model.points.size(); ++i)
    out << ++id << " 15 2 " << model.points[i].second << ' ' << i + 1 << ' '
        << model.points[i].first + 1 << '\n';
  for (const Segment& s : model.segments)
    out << ++id << " 1 2 " << s.marker << ' ' << curves.tagOf(s.marker) << ' ' << s.a + 1 << ' '
        << s.b + 1 << '\n';
  for (size_t t = 0; t < model.triangles.size(); ++t) {
    const Triangle& tri = model.triangles[t];
    out << ++id << " 2 2 " << model.tags[t] << ' ' << surfaces.tagOf(model.tags[t]) << ' '
        << tri[0] + 1 << ' ' << tri[1] + 1 << ' ' << tri[2] + 1 << '\n';
  }
  out << "$EndElements\n";
}

// The 4.1 entities: one point entity per marked vertex, one curve per segment marker, one
// surface per triangle tag; the nodes each entity's elements use, and the node blocks: every
// node is listed once, in the block of the first entity that uses it (a point entity, else a
// curve, else a surface). Unused nodes go with the first surface or curve.
struct Entities41 {
  std::vector<std::vector<int>> curveUses, surfaceUses;  // per entity: the nodes its elements use
  std::vector<std::vector<int>> pointNodes, curveNodes, surfaceNodes;  // the node blocks
};

Entities41 placeNodes(const std::string& path, const ModelView& model, const EntityTable& curves,
                      const EntityTable& surfaces) {
  const size_t numNodes = model.positions.size();
  const size_t numCurves = curves.values.size(), numSurfaces = surfaces.values.size();
  Entities41 e{std::vector<std::vector<int>>(numCurves), std::vector<std::vector<int>>(numSurfaces),
               std::vector<std::vector<int>>(model.points.size()),
               std::vector<std::vector<int>>(numCurves),
               std::vector<std::vector<int>>(numSurfaces)};
  std::vector<char> placed(numNodes, 0);
  for (size_t i = 0; i < model.points.size(); ++i) {
    const int v = model.points[i].first;
    e.pointNodes[i].push_back(v);
    placed[static_cast<size_t>(v)] = 1;
  }
  for (const Segment& s : model.segments)
    for (int v : {s.a, s.b})
      e.curveUses[static_cast<size_t>(curves.tagOf(s.marker) - 1)].push_back(v);
  for (size_t t = 0; t < model.triangles.size(); ++t)
    for (int v : model.triangles[t])
      e.surfaceUses[static_cast<size_t>(surfaces.tagOf(model.tags[t]) - 1)].push_back(v);
  auto place = [&](const std::vector<std::vector<int>>& uses,
                   std::vector<std::vector<int>>& blocks) {
    for (size_t entity = 0; entity < uses.size(); ++entity)
      for (int v : uses[entity])
        if (!placed[static_cast<size_t>(v)]) {
          placed[static_cast<size_t>(v)] = 1;
          blocks[entity].push_back(v);
        }
  };
  place(e.curveUses, e.curveNodes);
  place(e.surfaceUses, e.surfaceNodes);
  for (size_t v = 0; v < numNodes; ++v) {
    if (placed[v]) continue;
    if (numSurfaces > 0)
      e.surfaceNodes[0].push_back(static_cast<int>(v));
    else if (numCurves > 0)
      e.curveNodes[0].push_back(static_cast<int>(v));
    else
      throw FormatError(path, 0, "vertex " + std::to_string(v) + " is on no element");
  }
  return e;
}

void writeEntities41(TextWriter& out, const ModelView& model, const Entities41& e,
                     const EntityTable& curves, const EntityTable& surfaces) {
  out << "$Entities\n"
      << model.points.size() << ' ' << curves.values.size() << ' ' << surfaces.values.size()
      << " 0\n";
  for (size_t i = 0; i < model.points.size(); ++i) {
    const Vec2& p = model.positions[static_cast<size_t>(model.points[i].first)];
    out << i + 1 << ' ' << p.x() << ' ' << p.y() << " 0";
    writePhysical(out, model.points[i].second);
    out << '\n';
  }
  for (size_t c = 0; c < curves.values.size(); ++c) {
    out << c + 1 << ' ';
    writeBox(out, model.positions, e.curveUses[c]);
    writePhysical(out, curves.values[c]);
    out << " 0\n";
  }
  for (size_t f = 0; f < surfaces.values.size(); ++f) {
    out << f + 1 << ' ';
    writeBox(out, model.positions, e.surfaceUses[f]);
    writePhysical(out, surfaces.values[f]);
    out << " 0\n";
  }
  out << "$EndEntities\n";
}

void writeNodes41(TextWriter& out, const ModelView& model, const Entities41& e) {
  const size_t numNodes = model.positions.size();
  size_t blocks = 0;
  for (const auto* group : {&e.pointNodes, &e.curveNodes, &e.surfaceNodes})
    for (const auto& nodes : *group) blocks += nodes.empty() ? 0 : 1;
  out << "$Nodes\n"
      << blocks << ' ' << numNodes << ' ' << (numNodes ? 1 : 0) << ' ' << numNodes << '\n';
  int dim = 0;
  for (const auto* group : {&e.pointNodes, &e.curveNodes, &e.surfaceNodes}) {
    for (size_t entity = 0; entity < group->size(); ++entity) {
      const std::vector<int>& nodes = (*group)[entity];
      if (nodes.empty()) continue;
      out << dim << ' ' << entity + 1 << " 0 " << nodes.size() << '\n';
      for (int v : nodes) out << v + 1 << '\n';
      for (int v : nodes)
        out << model.positions[static_cast<size_t>(v)].x() << ' '
            << model.positions[static_cast<size_t>(v)].y() << " 0\n";
    }
    ++dim;
  }
  out << "$EndNodes\n";
}

void writeElements41(TextWriter& out, const ModelView& model, const EntityTable& curves,
                     const EntityTable& surfaces) {
  const size_t numCurves = curves.values.size(), numSurfaces = surfaces.values.size();
  std::vector<std::vector<size_t>> curveSegments(numCurves), surfaceTriangles(numSurfaces);
  for (size_t i = 0; i < model.segments.size(); ++i)
    curveSegments[static_cast<size_t>(curves.tagOf(model.segments[i].marker) - 1)].push_back(i);
  for (size_t t = 0; t < model.triangles.size(); ++t)
    surfaceTriangles[static_cast<size_t>(surfaces.tagOf(model.tags[t]) - 1)].push_back(t);
  const size_t numElements = model.numElements();
  out << "$Elements\n";
  out << model.points.size() + numCurves + numSurfaces << ' ' << numElements << ' '
      << (numElements ? 1 : 0) << ' ' << numElements << '\n';
  // Element tags follow the model's order, whatever block an element is in.
  const size_t firstSegment = model.points.size() + 1;
  const size_t firstTriangle = firstSegment + model.segments.size();
  for (size_t i = 0; i < model.points.size(); ++i)
    out << "0 " << i + 1 << " 15 1\n" << i + 1 << ' ' << model.points[i].first + 1 << '\n';
  for (size_t c = 0; c < numCurves; ++c) {
    out << "1 " << c + 1 << " 1 " << curveSegments[c].size() << '\n';
    for (size_t i : curveSegments[c])
      out << firstSegment + i << ' ' << model.segments[i].a + 1 << ' ' << model.segments[i].b + 1
          << '\n';
  }
  for (size_t f = 0; f < numSurfaces; ++f) {
    out << "2 " << f + 1 << " 2 " << surfaceTriangles[f].size() << '\n';
    for (size_t t : surfaceTriangles[f]) {
      const Triangle& tri = model.triangles[t];
      out << firstTriangle + t << ' ' << tri[0] + 1 << ' ' << tri[1] + 1 << ' ' << tri[2] + 1
          << '\n';
    }
  }
  out << "$EndElements\n";
}

void writeModel(const std::string& path, const MshModel& input, MshVersion version) {
  const ModelView model{*input.positions, input.points, *input.segments, *input.triangles,
                        input.tags};
  for (const auto& [v, marker] : model.points) checkPhysical(path, marker, "vertex marker");
  for (const Segment& s : model.segments) checkPhysical(path, s.marker, "segment marker");
  for (int tag : model.tags) checkPhysical(path, tag, "triangle tag");
  if (model.numElements() == 0)
    throw FormatError(path, 0, "nothing to write: no points, segments or triangles");

  std::vector<int> segmentMarkers;
  for (const Segment& s : model.segments) segmentMarkers.push_back(s.marker);
  const EntityTable curves(segmentMarkers), surfaces(model.tags);
  TextWriter out;
  if (version == MshVersion::V22) {
    writeMsh22(out, model, curves, surfaces);
  } else {
    const Entities41 entities = placeNodes(path, model, curves, surfaces);
    out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
    writeEntities41(out, model, entities, curves, surfaces);
    writeNodes41(out, model, entities);
    writeElements41(out, model, curves, surfaces);
  }
  out.save(path);
}

}  // namespace

MshContents readMsh(const std::string& path) {
  return MshReader(path).read();
}

void writeMsh(const std::string& path, const TriMesh& mesh, MshVersion version) {
  std::vector<int> tags(mesh.triangles.size(), 0);
  for (size_t t = 0; t < tags.size() && t < mesh.tags.size(); ++t) tags[t] = mesh.tags[t];
  writeModel(path, {&mesh.points, {}, &mesh.segments, &mesh.triangles, std::move(tags)}, version);
}

void writeMsh(const std::string& path, const Domain& domain, MshVersion version) {
  std::vector<Vec2> positions;
  std::vector<char> onSegment(domain.vertices.size(), 0);
  for (const Segment& s : domain.segments) {
    for (int v : {s.a, s.b}) {
      if (v < 0 || v >= static_cast<int>(domain.vertices.size()))
        throw FormatError(path, 0,
                          "a segment names vertex " + std::to_string(v) + ", which does not exist");
      onSegment[static_cast<size_t>(v)] = 1;
    }
  }
  const std::vector<Triangle> noTriangles;
  MshModel model{&positions, {}, &domain.segments, &noTriangles, {}};
  for (size_t v = 0; v < domain.vertices.size(); ++v) {
    positions.push_back(domain.vertices[v].position);
    if (domain.vertices[v].marker != 0 || !onSegment[v])
      model.points.push_back({static_cast<int>(v), domain.vertices[v].marker});
  }
  writeModel(path, model, version);
}

}  // namespace fm
