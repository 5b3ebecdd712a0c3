#include "core/io/gmsh_format.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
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

// Tags (node or element numbers) to indices: an array for the dense tags files usually have,
// a hash map for the others. The array only grows to about twice the tags it holds, so a
// hostile tag of 10^18 costs no memory.
class TagIndex {
 public:
  // False when the tag is there already.
  bool add(long long tag, int index) {
    if (tag >= 0 && tag < static_cast<long long>(dense_.size()) + 2 * count_ + kSlack) {
      if (tag >= static_cast<long long>(dense_.size()))
        dense_.resize(std::max(static_cast<size_t>(tag) + 1, 2 * dense_.size()), -1);
      int& slot = dense_[static_cast<size_t>(tag)];
      if (slot >= 0) return false;
      slot = index;
    } else if (!sparse_.emplace(tag, index).second) {
      return false;
    }
    ++count_;
    return true;
  }
  // The index of tag, -1 when it is not there.
  int find(long long tag) const {
    if (tag >= 0 && tag < static_cast<long long>(dense_.size()))
      return dense_[static_cast<size_t>(tag)];
    const auto found = sparse_.find(tag);
    return found == sparse_.end() ? -1 : found->second;
  }
  // Every (tag, index), in the order of the tags.
  std::vector<std::pair<long long, int>> sorted() const {
    std::vector<std::pair<long long, int>> all;
    all.reserve(static_cast<size_t>(count_));
    for (size_t tag = 0; tag < dense_.size(); ++tag)
      if (dense_[tag] >= 0) all.emplace_back(static_cast<long long>(tag), dense_[tag]);
    if (!sparse_.empty()) {
      all.insert(all.end(), sparse_.begin(), sparse_.end());
      std::sort(all.begin(), all.end());
    }
    return all;
  }
  void set(long long tag, int index) {
    if (tag >= 0 && tag < static_cast<long long>(dense_.size()))
      dense_[static_cast<size_t>(tag)] = index;
    else
      sparse_[tag] = index;
  }

 private:
  static constexpr long long kSlack = 1 << 16;
  std::vector<int> dense_;
  std::unordered_map<long long, int> sparse_;
  long long count_ = 0;
};

// Reads the raw values of a binary section from where a text reader stands. Every read is
// checked against the file's end, and every count against the bytes left, so a hostile count
// never makes a large allocation.
class BinaryCursor {
 public:
  explicit BinaryCursor(const TextReader& in) : in_(in), text_(in.text()), at_(in.offset()) {}

  template <typename T>
  T get(std::string_view what) {
    if (text_.size() - at_ < sizeof(T)) fail("the file ends inside " + std::string(what));
    T value;
    std::memcpy(&value, text_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  // A count of items of at least `bytesEach` bytes that the rest of the file can hold.
  size_t count(std::string_view what, size_t bytesEach) {
    const std::uint64_t n = get<std::uint64_t>(what);
    if (n > (text_.size() - at_) / bytesEach)
      fail(std::string(what) + " " + std::to_string(n) +
           " is more than the rest of the file holds");
    return static_cast<size_t>(n);
  }
  // A size_t tag, at most `hi`.
  long long tag(std::string_view what, long long lo, long long hi) {
    const std::uint64_t value = get<std::uint64_t>(what);
    if (value < static_cast<std::uint64_t>(lo) || value > static_cast<std::uint64_t>(hi))
      fail(std::string(what) + " " + std::to_string(value) + " is out of range [" +
           std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<long long>(value);
  }
  int integer(std::string_view what, int lo, int hi) {
    const int value = get<int>(what);
    if (value < lo || value > hi)
      fail(std::string(what) + " " + std::to_string(value) + " is out of range [" +
           std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return value;
  }
  double real(std::string_view what) {
    const double value = get<double>(what);
    if (!std::isfinite(value)) fail(std::string(what) + " is not finite");
    return value;
  }
  size_t offset() const { return at_; }
  [[noreturn]] void fail(const std::string& problem) const {
    throw FormatError(in_.path(), 0, "at byte " + std::to_string(at_) + ": " + problem);
  }

 private:
  const TextReader& in_;
  std::string_view text_;
  size_t at_;
};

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
  void requireData(const std::string& what) {
    requireDataWith([&] { return what; });
  }
  // The next line, which must not be a section marker: a count that promises more lines than a
  // section holds stops at its $End line. `what()` describes the line, only when it is missing.
  template <typename Describe>
  void requireDataWith(Describe&& what) {
    in_.requireWith(what);
    if (in_.token(0).front() == '$')
      in_.fail("expected " + std::string(what()) + ", found " + quoted(in_.token(0)));
  }
  void expectEnd(const std::string& name);
  void readEntitiesBinary();
  void readNodesBinary();
  void readElementsBinary();
  void addNode(long long tag, size_t firstCoordinate);
  void addNode(long long tag, double x, double y, double z, std::string_view zText);
  int nodeAt(size_t token) const;
  int nodeOf(long long tag) const;
  void addElement(long long tag, long long type, int physical, size_t firstNode);
  // An element whose corner i is the node nodeIndex(i) (nodesOf(type) corners).
  template <typename NodeIndex>
  void addElementWith(long long tag, long long type, int physical, NodeIndex&& nodeIndex);
  void checkSupported(long long type) const;
  // A FormatError at the current line, or at the byte a binary section is read at.
  [[noreturn]] void fail(const std::string& problem) const;
  void sortNodes();
  void sortElements();

  TextReader in_;
  MshVersion version_ = MshVersion::V41;
  bool binary_ = false;
  const class BinaryCursor* cursor_ = nullptr;  // while a binary section is read
  TagIndex nodeIndex_;
  std::map<std::pair<int, int>, int> entityPhysical_;
  bool haveEntities_ = false, haveNodes_ = false, haveElements_ = false;
  TagIndex elementTags_;
  ElementLists lists_;
  std::vector<long long> pointIds_, segmentIds_, triangleIds_;  // element tags, for the order
};

// Numbers the nodes in the order of their tags, so a mesh keeps its vertex order through a write
// and a read whatever the order of the blocks.
void MshReader::sortNodes() {
  const std::vector<std::pair<long long, int>> order = nodeIndex_.sorted();
  std::vector<Vec2> sorted(order.size());
  for (size_t rank = 0; rank < order.size(); ++rank) {
    sorted[rank] = lists_.points[static_cast<size_t>(order[rank].second)];
    nodeIndex_.set(order[rank].first, static_cast<int>(rank));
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
  if (type == 1 && version_ != MshVersion::V41)
    in_.fail(
        "binary .msh files are read in version 4.1 only; save as 4.1 (gmsh -format msh41) "
        "or as ASCII (gmsh option -bin off)");
  const long long dataSize = in_.integer(2, "data size", 1, 16);
  if (type == 1) {
    if (dataSize != 8)
      in_.fail("binary .msh with a data size of " + std::to_string(dataSize) +
               " is not supported; FrontMesh reads 8 (64-bit sizes)");
    binary_ = true;
    BinaryCursor bytes(in_);
    if (bytes.get<int>("the byte order mark") != 1)
      bytes.fail("the file's byte order is not this machine's (the integer 1 reads otherwise)");
    in_.seek(bytes.offset());
  }
  expectEnd("MeshFormat");
}

void MshReader::readPhysicalNames() {
  requireData("the number of physical names");
  in_.expectTokens(1, 1, "physical name count");
  const int count = in_.count(0, "physical name count");
  for (int k = 0; k < count; ++k) {
    requireDataWith(
        [&] { return "physical name " + std::to_string(k + 1) + " of " + std::to_string(count); });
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
      requireDataWith([&] {
        return "entity " + std::to_string(k + 1) + " of dimension " + std::to_string(dim);
      });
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
  addNode(tag, x, y, z, in_.token(firstCoordinate + 2));
}

void MshReader::addNode(long long tag, double x, double y, double z, std::string_view zText) {
  if (z != 0)
    fail("node " + std::to_string(tag) + " has z = " + std::string(zText) +
         "; only meshes in the plane z = 0 are read");
  if (!nodeIndex_.add(tag, static_cast<int>(lists_.points.size())))
    fail("node " + std::to_string(tag) + " is defined twice");
  lists_.points.emplace_back(x, y);
}

void MshReader::readNodes22() {
  requireData("the node count");
  in_.expectTokens(1, 1, "node count");
  const int count = in_.count(0, "node count");
  for (int k = 0; k < count; ++k) {
    requireDataWith(
        [&] { return "node " + std::to_string(k + 1) + " of " + std::to_string(count); });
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
    requireDataWith(
        [&] { return "node block " + std::to_string(b + 1) + " of " + std::to_string(blocks); });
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
      requireDataWith(
          [&] { return "node tag " + std::to_string(k + 1) + " of " + std::to_string(count); });
      in_.expectTokens(1, 1, "node tag line");
      tags.push_back(in_.integer(0, "node tag", std::max(1LL, minTag), maxTag));
    }
    const size_t fields = 3 + (parametric && dim > 0 && dim < 3 ? static_cast<size_t>(dim) : 0);
    for (int k = 0; k < count; ++k) {
      requireDataWith(
          [&] { return "coordinates of node " + std::to_string(tags[static_cast<size_t>(k)]); });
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
  return nodeOf(in_.integer(token, "node tag", 1, kMaxTag));
}

int MshReader::nodeOf(long long tag) const {
  const int found = nodeIndex_.find(tag);
  if (found < 0) fail("node " + std::to_string(tag) + " is not in $Nodes");
  return found;
}

void MshReader::checkSupported(long long type) const {
  if (nodesOf(type) == 0)
    fail("element type " + typeName(type) +
         " is not supported; FrontMesh reads points (15), lines (1) and triangles (2)");
}

void MshReader::addElement(long long tag, long long type, int physical, size_t firstNode) {
  addElementWith(tag, type, physical, [&](size_t i) { return nodeAt(firstNode + i); });
}

template <typename NodeIndex>
void MshReader::addElementWith(long long tag, long long type, int physical, NodeIndex&& nodeIndex) {
  if (!elementTags_.add(tag, 0)) fail("element " + std::to_string(tag) + " is defined twice");
  const int n = nodesOf(type);
  std::array<int, 3> ids{};
  for (int i = 0; i < n; ++i) ids[static_cast<size_t>(i)] = nodeIndex(static_cast<size_t>(i));
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (ids[static_cast<size_t>(i)] == ids[static_cast<size_t>(j)])
        fail("element " + std::to_string(tag) + " uses the same node twice");
  const int line = binary_ ? 0 : in_.lineNumber();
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
    requireDataWith(
        [&] { return "element " + std::to_string(k + 1) + " of " + std::to_string(count); });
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
    requireDataWith(
        [&] { return "element block " + std::to_string(b + 1) + " of " + std::to_string(blocks); });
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
      requireDataWith([&] {
        return "element " + std::to_string(k + 1) + " of " + std::to_string(count) +
               " in the block";
      });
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

void MshReader::fail(const std::string& problem) const {
  if (cursor_) cursor_->fail(problem);
  in_.fail(problem);
}

// The binary sections hold the ASCII 4.1 sections' numbers in order: entity tags, types and
// flags as int, counts and node and element tags as size_t, coordinates as double. Each ends
// with a newline before its $End line.
void MshReader::readEntitiesBinary() {
  if (haveEntities_) in_.fail("a second $Entities section");
  haveEntities_ = true;
  BinaryCursor bytes(in_);
  cursor_ = &bytes;
  std::array<size_t, 4> counts{};
  for (size_t d = 0; d < 4; ++d) counts[d] = bytes.count("entity count", 4 + 3 * 8 + 8);
  for (int dim = 0; dim < 4; ++dim) {
    for (size_t k = 0; k < counts[static_cast<size_t>(dim)]; ++k) {
      const int tag = bytes.integer("entity tag", 1, static_cast<int>(kMaxInt));
      for (int i = 0; i < (dim == 0 ? 3 : 6); ++i) bytes.real("entity coordinate");
      const size_t physicals = bytes.count("physical tag count", sizeof(int));
      int physical = 0;
      for (size_t p = 0; p < physicals; ++p) {
        const int value =
            bytes.integer("physical tag", static_cast<int>(-kMaxInt), static_cast<int>(kMaxInt));
        if (p == 0) physical = value;
      }
      if (dim > 0) {
        const size_t bounding = bytes.count("bounding entity count", sizeof(int));
        for (size_t b = 0; b < bounding; ++b) bytes.get<int>("bounding entity tag");
      }
      if (!entityPhysical_.emplace(std::make_pair(dim, tag), physical).second)
        bytes.fail("entity " + std::to_string(tag) + " of dimension " + std::to_string(dim) +
                   " is defined twice");
    }
  }
  cursor_ = nullptr;
  in_.seek(bytes.offset());
  expectEnd("Entities");
}

void MshReader::readNodesBinary() {
  BinaryCursor bytes(in_);
  cursor_ = &bytes;
  const size_t blocks = bytes.count("node block count", 4 * 3 + 8);
  const size_t total = bytes.count("node count", 8 + 3 * 8);
  const long long minTag = bytes.tag("smallest node tag", 0, kMaxTag);
  const long long maxTag = bytes.tag("largest node tag", 0, kMaxTag);
  size_t seen = 0;
  lists_.points.reserve(total);
  for (size_t b = 0; b < blocks; ++b) {
    const int dim = bytes.integer("entity dimension", 0, 3);
    bytes.integer("entity tag", 1, static_cast<int>(kMaxInt));
    const bool parametric = bytes.integer("parametric flag", 0, 1) == 1;
    const size_t fields = 3 + (parametric && dim > 0 && dim < 3 ? static_cast<size_t>(dim) : 0);
    const size_t count = bytes.count("node count of the block", 8 + fields * 8);
    seen += count;
    if (seen > total)
      bytes.fail("the blocks hold more nodes than the header's " + std::to_string(total));
    std::vector<long long> tags(count);
    for (long long& tag : tags) tag = bytes.tag("node tag", std::max(1LL, minTag), maxTag);
    for (size_t k = 0; k < count; ++k) {
      const double x = bytes.real("x"), y = bytes.real("y"), z = bytes.real("z");
      for (size_t i = 3; i < fields; ++i) bytes.real("parametric coordinate");
      char zText[32];
      const auto zEnd = std::to_chars(zText, zText + sizeof zText, z).ptr;
      addNode(tags[k], x, y, z, std::string_view(zText, static_cast<size_t>(zEnd - zText)));
    }
  }
  if (seen != total)
    bytes.fail("the header announces " + std::to_string(total) + " nodes, the blocks hold " +
               std::to_string(seen));
  cursor_ = nullptr;
  in_.seek(bytes.offset());
  expectEnd("Nodes");
  sortNodes();
}

void MshReader::readElementsBinary() {
  BinaryCursor bytes(in_);
  cursor_ = &bytes;
  const size_t blocks = bytes.count("element block count", 4 * 3 + 8);
  const size_t total = bytes.count("element count", 2 * 8);
  const long long minTag = bytes.tag("smallest element tag", 0, kMaxTag);
  const long long maxTag = bytes.tag("largest element tag", 0, kMaxTag);
  size_t seen = 0;
  for (size_t b = 0; b < blocks; ++b) {
    const int dim = bytes.integer("entity dimension", 0, 3);
    const int entity = bytes.integer("entity tag", 1, static_cast<int>(kMaxInt));
    const int type = bytes.integer("element type", 1, static_cast<int>(kMaxInt));
    checkSupported(type);
    if (dimensionOf(type) != dim)
      bytes.fail("element type " + std::to_string(type) + " in an entity of dimension " +
                 std::to_string(dim));
    const size_t nodes = static_cast<size_t>(nodesOf(type));
    const size_t count = bytes.count("element count of the block", 8 * (1 + nodes));
    seen += count;
    if (seen > total)
      bytes.fail("the blocks hold more elements than the header's " + std::to_string(total));
    int physical = 0;
    if (haveEntities_) {
      const auto found = entityPhysical_.find({dim, entity});
      if (found == entityPhysical_.end())
        bytes.fail("entity " + std::to_string(entity) + " of dimension " + std::to_string(dim) +
                   " is not in $Entities");
      physical = found->second;
    }
    for (size_t k = 0; k < count; ++k) {
      const long long tag = bytes.tag("element tag", std::max(1LL, minTag), maxTag);
      std::array<long long, 3> corners{};
      for (size_t i = 0; i < nodes; ++i) corners[i] = bytes.tag("node tag", 1, kMaxTag);
      addElementWith(tag, type, physical, [&](size_t i) { return nodeOf(corners[i]); });
    }
  }
  if (seen != total)
    bytes.fail("the header announces " + std::to_string(total) + " elements, the blocks hold " +
               std::to_string(seen));
  cursor_ = nullptr;
  in_.seek(bytes.offset());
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
      binary_ ? readEntitiesBinary() : readEntities();
    } else if (name == "PartitionedEntities") {
      in_.fail("partitioned meshes are not supported; save the unpartitioned mesh");
    } else if (name == "Nodes") {
      if (haveNodes_) in_.fail("a second $Nodes section");
      haveNodes_ = true;
      binary_ ? readNodesBinary() : version_ == MshVersion::V22 ? readNodes22() : readNodes41();
    } else if (name == "Elements") {
      if (!haveNodes_) in_.fail("$Elements before $Nodes");
      if (haveElements_) in_.fail("a second $Elements section");
      haveElements_ = true;
      binary_                       ? readElementsBinary()
      : version_ == MshVersion::V22 ? readElements22()
                                    : readElements41();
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

void writeBox(TextWriter& out, const BBox& box) {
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

// Bytes a chunk of lines takes, about: reserved up front so a chunk is formatted in one buffer.
constexpr size_t kNodeLineBytes = 48, kTriangleLineBytes = 40;

void writeMsh22(TextPieces& file, const ModelView& model, const EntityTable& curves,
                const EntityTable& surfaces) {
  const size_t numNodes = model.positions.size();
  file.out() << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << numNodes << '\n';
  file.formatEach(numNodes, [&](TextWriter& out, size_t begin, size_t end) {
    out.reserve((end - begin) * kNodeLineBytes);
    for (size_t v = begin; v < end; ++v)
      out << v + 1 << ' ' << model.positions[v].x() << ' ' << model.positions[v].y() << " 0\n";
  });
  file.out() << "$EndNodes\n$Elements\n" << model.numElements() << '\n';
  size_t id = 0;
  for (size_t i = 0; i < model.points.size(); ++i)
    file.out() << ++id << " 15 2 " << model.points[i].second << ' ' << i + 1 << ' '
               << model.points[i].first + 1 << '\n';
  for (const Segment& s : model.segments)
    file.out() << ++id << " 1 2 " << s.marker << ' ' << curves.tagOf(s.marker) << ' ' << s.a + 1
               << ' ' << s.b + 1 << '\n';
  file.formatEach(model.triangles.size(), [&](TextWriter& out, size_t begin, size_t end) {
    out.reserve((end - begin) * kTriangleLineBytes);
    for (size_t t = begin; t < end; ++t) {
      const Triangle& tri = model.triangles[t];
      out << id + t + 1 << " 2 2 " << model.tags[t] << ' ' << surfaces.tagOf(model.tags[t]) << ' '
          << tri[0] + 1 << ' ' << tri[1] + 1 << ' ' << tri[2] + 1 << '\n';
    }
  });
  file.out() << "$EndElements\n";
}

// The 4.1 entities: one point entity per marked vertex, one curve per segment marker, one
// surface per triangle tag; the nodes each entity's elements use, and the node blocks: every
// node is listed once, in the block of the first entity that uses it (a point entity, else a
// curve, else a surface). Unused nodes go with the first surface or curve. The elements of
// each curve and surface, in the model's order.
struct Entities41 {
  std::vector<BBox> curveBoxes, surfaceBoxes;  // of the nodes each entity's elements use
  std::vector<std::vector<int>> pointNodes, curveNodes, surfaceNodes;  // the node blocks
  std::vector<std::vector<size_t>> curveSegments, surfaceTriangles;
  size_t numBlocks() const {
    size_t blocks = 0;
    for (const auto* group : {&pointNodes, &curveNodes, &surfaceNodes})
      for (const auto& nodes : *group) blocks += nodes.empty() ? 0 : 1;
    return blocks;
  }
};

Entities41 placeNodes(const std::string& path, const ModelView& model, const EntityTable& curves,
                      const EntityTable& surfaces) {
  const size_t numNodes = model.positions.size();
  const size_t numCurves = curves.values.size(), numSurfaces = surfaces.values.size();
  Entities41 e;
  e.curveBoxes.resize(numCurves);
  e.surfaceBoxes.resize(numSurfaces);
  e.pointNodes.resize(model.points.size());
  e.curveNodes.resize(numCurves);
  e.surfaceNodes.resize(numSurfaces);
  e.curveSegments.resize(numCurves);
  e.surfaceTriangles.resize(numSurfaces);
  for (size_t i = 0; i < model.segments.size(); ++i)
    e.curveSegments[static_cast<size_t>(curves.tagOf(model.segments[i].marker) - 1)].push_back(i);
  for (size_t t = 0; t < model.triangles.size(); ++t)
    e.surfaceTriangles[static_cast<size_t>(surfaces.tagOf(model.tags[t]) - 1)].push_back(t);

  std::vector<char> placed(numNodes, 0);
  for (size_t i = 0; i < model.points.size(); ++i) {
    const int v = model.points[i].first;
    e.pointNodes[i].push_back(v);
    placed[static_cast<size_t>(v)] = 1;
  }
  auto use = [&](int v, BBox& box, std::vector<int>& block) {
    box.extend(model.positions[static_cast<size_t>(v)]);
    if (!placed[static_cast<size_t>(v)]) {
      placed[static_cast<size_t>(v)] = 1;
      block.push_back(v);
    }
  };
  // Segments of one curve in order, each endpoint a then b, as they are listed.
  for (size_t c = 0; c < numCurves; ++c)
    for (size_t i : e.curveSegments[c])
      for (int v : {model.segments[i].a, model.segments[i].b})
        use(v, e.curveBoxes[c], e.curveNodes[c]);
  for (size_t f = 0; f < numSurfaces; ++f)
    for (size_t t : e.surfaceTriangles[f])
      for (int v : model.triangles[t]) use(v, e.surfaceBoxes[f], e.surfaceNodes[f]);
  for (auto* boxes : {&e.curveBoxes, &e.surfaceBoxes})
    for (BBox& box : *boxes)
      if (box.empty()) box.extend(Vec2(0, 0));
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
    writeBox(out, e.curveBoxes[c]);
    writePhysical(out, curves.values[c]);
    out << " 0\n";
  }
  for (size_t f = 0; f < surfaces.values.size(); ++f) {
    out << f + 1 << ' ';
    writeBox(out, e.surfaceBoxes[f]);
    writePhysical(out, surfaces.values[f]);
    out << " 0\n";
  }
  out << "$EndEntities\n";
}

void writeNodes41(TextPieces& file, const ModelView& model, const Entities41& e) {
  const size_t numNodes = model.positions.size();
  file.out() << "$Nodes\n"
             << e.numBlocks() << ' ' << numNodes << ' ' << (numNodes ? 1 : 0) << ' ' << numNodes
             << '\n';
  int dim = 0;
  for (const auto* group : {&e.pointNodes, &e.curveNodes, &e.surfaceNodes}) {
    for (size_t entity = 0; entity < group->size(); ++entity) {
      const std::vector<int>& nodes = (*group)[entity];
      if (nodes.empty()) continue;
      file.out() << dim << ' ' << entity + 1 << " 0 " << nodes.size() << '\n';
      file.formatEach(nodes.size(), [&](TextWriter& out, size_t begin, size_t end) {
        out.reserve((end - begin) * 12);
        for (size_t k = begin; k < end; ++k) out << nodes[k] + 1 << '\n';
      });
      file.formatEach(nodes.size(), [&](TextWriter& out, size_t begin, size_t end) {
        out.reserve((end - begin) * kNodeLineBytes);
        for (size_t k = begin; k < end; ++k) {
          const Vec2& p = model.positions[static_cast<size_t>(nodes[k])];
          out << p.x() << ' ' << p.y() << " 0\n";
        }
      });
    }
    ++dim;
  }
  file.out() << "$EndNodes\n";
}

void writeElements41(TextPieces& file, const ModelView& model, const Entities41& e) {
  const size_t numCurves = e.curveSegments.size(), numSurfaces = e.surfaceTriangles.size();
  const size_t numElements = model.numElements();
  file.out() << "$Elements\n"
             << model.points.size() + numCurves + numSurfaces << ' ' << numElements << ' '
             << (numElements ? 1 : 0) << ' ' << numElements << '\n';
  // Element tags follow the model's order, whatever block an element is in.
  const size_t firstSegment = model.points.size() + 1;
  const size_t firstTriangle = firstSegment + model.segments.size();
  for (size_t i = 0; i < model.points.size(); ++i)
    file.out() << "0 " << i + 1 << " 15 1\n" << i + 1 << ' ' << model.points[i].first + 1 << '\n';
  for (size_t c = 0; c < numCurves; ++c) {
    file.out() << "1 " << c + 1 << " 1 " << e.curveSegments[c].size() << '\n';
    for (size_t i : e.curveSegments[c])
      file.out() << firstSegment + i << ' ' << model.segments[i].a + 1 << ' '
                 << model.segments[i].b + 1 << '\n';
  }
  for (size_t f = 0; f < numSurfaces; ++f) {
    const std::vector<size_t>& triangles = e.surfaceTriangles[f];
    file.out() << "2 " << f + 1 << " 2 " << triangles.size() << '\n';
    file.formatEach(triangles.size(), [&](TextWriter& out, size_t begin, size_t end) {
      out.reserve((end - begin) * kTriangleLineBytes);
      for (size_t k = begin; k < end; ++k) {
        const size_t t = triangles[k];
        const Triangle& tri = model.triangles[t];
        out << firstTriangle + t << ' ' << tri[0] + 1 << ' ' << tri[1] + 1 << ' ' << tri[2] + 1
            << '\n';
      }
    });
  }
  file.out() << "$EndElements\n";
}

// Binary 4.1: the same sections and blocks as the ASCII file, with each number in its binary
// type (int for entity tags and types, size_t for counts and node and element tags, double for
// coordinates), little-endian as this machine writes them.
using Size = std::uint64_t;
static_assert(sizeof(size_t) == sizeof(Size), "binary .msh 4.1 has a data size of 8");

void writePhysicalBinary(TextWriter& out, int value) {
  out.bytes(Size{value != 0 ? 1u : 0u});
  if (value != 0) out.bytes(value);
}

void writeBoxBinary(TextWriter& out, const BBox& box) {
  for (double value : {box.min.x(), box.min.y(), 0.0, box.max.x(), box.max.y(), 0.0})
    out.bytes(value);
}

void writeMsh41Binary(TextPieces& file, const ModelView& model, const Entities41& e,
                      const EntityTable& curves, const EntityTable& surfaces) {
  TextWriter& head = file.out();
  head << "$MeshFormat\n4.1 1 8\n";
  head.bytes(int{1});
  head << "\n$EndMeshFormat\n$Entities\n";
  for (size_t count :
       {model.points.size(), curves.values.size(), surfaces.values.size(), size_t{0}})
    head.bytes(Size{count});
  for (size_t i = 0; i < model.points.size(); ++i) {
    const Vec2& p = model.positions[static_cast<size_t>(model.points[i].first)];
    head.bytes(static_cast<int>(i + 1)).bytes(p.x()).bytes(p.y()).bytes(0.0);
    writePhysicalBinary(head, model.points[i].second);
  }
  for (const auto& [table, boxes] :
       {std::pair{&curves, &e.curveBoxes}, std::pair{&surfaces, &e.surfaceBoxes}}) {
    for (size_t k = 0; k < table->values.size(); ++k) {
      head.bytes(static_cast<int>(k + 1));
      writeBoxBinary(head, (*boxes)[k]);
      writePhysicalBinary(head, table->values[k]);
      head.bytes(Size{0});  // no bounding entities
    }
  }
  head << "\n$EndEntities\n$Nodes\n";

  const size_t numNodes = model.positions.size();
  for (size_t value : {e.numBlocks(), numNodes, size_t{numNodes ? 1u : 0u}, numNodes})
    head.bytes(Size{value});
  int dim = 0;
  for (const auto* group : {&e.pointNodes, &e.curveNodes, &e.surfaceNodes}) {
    for (size_t entity = 0; entity < group->size(); ++entity) {
      const std::vector<int>& nodes = (*group)[entity];
      if (nodes.empty()) continue;
      file.out()
          .bytes(dim)
          .bytes(static_cast<int>(entity + 1))
          .bytes(int{0})
          .bytes(Size{nodes.size()});
      file.formatEach(nodes.size(), [&](TextWriter& out, size_t begin, size_t end) {
        out.reserve((end - begin) * sizeof(Size));
        for (size_t k = begin; k < end; ++k) out.bytes(static_cast<Size>(nodes[k]) + 1);
      });
      file.formatEach(nodes.size(), [&](TextWriter& out, size_t begin, size_t end) {
        out.reserve((end - begin) * 3 * sizeof(double));
        for (size_t k = begin; k < end; ++k) {
          const Vec2& p = model.positions[static_cast<size_t>(nodes[k])];
          out.bytes(p.x()).bytes(p.y()).bytes(0.0);
        }
      });
    }
    ++dim;
  }
  file.out() << "\n$EndNodes\n$Elements\n";

  const size_t numCurves = e.curveSegments.size(), numSurfaces = e.surfaceTriangles.size();
  const size_t numElements = model.numElements();
  for (size_t value : {model.points.size() + numCurves + numSurfaces, numElements,
                       size_t{numElements ? 1u : 0u}, numElements})
    file.out().bytes(Size{value});
  const size_t firstSegment = model.points.size() + 1;
  const size_t firstTriangle = firstSegment + model.segments.size();
  for (size_t i = 0; i < model.points.size(); ++i)
    file.out()
        .bytes(int{0})
        .bytes(static_cast<int>(i + 1))
        .bytes(int{15})
        .bytes(Size{1})
        .bytes(Size{i + 1})
        .bytes(static_cast<Size>(model.points[i].first) + 1);
  for (size_t c = 0; c < numCurves; ++c) {
    file.out()
        .bytes(int{1})
        .bytes(static_cast<int>(c + 1))
        .bytes(int{1})
        .bytes(Size{e.curveSegments[c].size()});
    for (size_t i : e.curveSegments[c])
      file.out()
          .bytes(Size{firstSegment + i})
          .bytes(static_cast<Size>(model.segments[i].a) + 1)
          .bytes(static_cast<Size>(model.segments[i].b) + 1);
  }
  for (size_t f = 0; f < numSurfaces; ++f) {
    const std::vector<size_t>& triangles = e.surfaceTriangles[f];
    file.out()
        .bytes(int{2})
        .bytes(static_cast<int>(f + 1))
        .bytes(int{2})
        .bytes(Size{triangles.size()});
    file.formatEach(triangles.size(), [&](TextWriter& out, size_t begin, size_t end) {
      out.reserve((end - begin) * 4 * sizeof(Size));
      for (size_t k = begin; k < end; ++k) {
        const size_t t = triangles[k];
        out.bytes(Size{firstTriangle + t});
        for (int v : model.triangles[t]) out.bytes(static_cast<Size>(v) + 1);
      }
    });
  }
  file.out() << "\n$EndElements\n";
}

void writeModel(const std::string& path, const MshModel& input, const MshWriteOptions& options) {
  const ModelView model{*input.positions, input.points, *input.segments, *input.triangles,
                        input.tags};
  for (const auto& [v, marker] : model.points) checkPhysical(path, marker, "vertex marker");
  for (const Segment& s : model.segments) checkPhysical(path, s.marker, "segment marker");
  for (int tag : model.tags) checkPhysical(path, tag, "triangle tag");
  if (model.numElements() == 0)
    throw FormatError(path, 0, "nothing to write: no points, segments or triangles");
  if (options.binary && options.version != MshVersion::V41)
    throw FormatError(path, 0, "binary .msh files are written in version 4.1 only");

  std::vector<int> segmentMarkers;
  for (const Segment& s : model.segments) segmentMarkers.push_back(s.marker);
  const EntityTable curves(segmentMarkers), surfaces(model.tags);
  TextPieces file(options.threads);
  if (options.version == MshVersion::V22) {
    writeMsh22(file, model, curves, surfaces);
  } else {
    const Entities41 entities = placeNodes(path, model, curves, surfaces);
    if (options.binary) {
      writeMsh41Binary(file, model, entities, curves, surfaces);
    } else {
      file.out() << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
      writeEntities41(file.out(), model, entities, curves, surfaces);
      writeNodes41(file, model, entities);
      writeElements41(file, model, entities);
    }
  }
  file.save(path);
}

}  // namespace

MshContents readMsh(const std::string& path) {
  return MshReader(path).read();
}

void writeMsh(const std::string& path, const TriMesh& mesh, const MshWriteOptions& options) {
  std::vector<int> tags(mesh.triangles.size(), 0);
  for (size_t t = 0; t < tags.size() && t < mesh.tags.size(); ++t) tags[t] = mesh.tags[t];
  writeModel(path, {&mesh.points, {}, &mesh.segments, &mesh.triangles, std::move(tags)}, options);
}

void writeMsh(const std::string& path, const Domain& domain, const MshWriteOptions& options) {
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
  writeModel(path, model, options);
}

void writeMsh(const std::string& path, const TriMesh& mesh, MshVersion version) {
  writeMsh(path, mesh, MshWriteOptions{version});
}

void writeMsh(const std::string& path, const Domain& domain, MshVersion version) {
  writeMsh(path, domain, MshWriteOptions{version});
}

}  // namespace fm
