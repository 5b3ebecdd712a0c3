#include "core/io/project_format.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>

#include "core/io/mesh_assembly.h"
#include "core/io/text_io.h"
#include "core/pipeline/make_mesher.h"

namespace fm {

namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

constexpr const char* kFormatName = "frontmesh-project";

std::vector<std::string> pointerTokens(const std::string& pointer) {
  std::vector<std::string> tokens;
  size_t start = 1;
  while (start <= pointer.size() && !pointer.empty()) {
    const size_t end = std::min(pointer.find('/', start), pointer.size());
    tokens.push_back(pointer.substr(start, end - start));
    start = end + 1;
  }
  return tokens;
}

std::string child(const std::string& pointer, const std::string& key) {
  return pointer + "/" + key;
}

std::string child(const std::string& pointer, size_t index) {
  return pointer + "/" + std::to_string(index);
}

// A walk over JSON text that is known to be valid, tracking lines.
class JsonScanner {
 public:
  explicit JsonScanner(const std::string& text) : text_(text) {}

  // The line of the value at the path, or of the deepest ancestor found.
  int lineOf(const std::vector<std::string>& path) {
    skipSpace();
    return find(path, 0);
  }

 private:
  int find(const std::vector<std::string>& path, size_t depth) {
    skipSpace();
    const int here = line_;
    if (depth == path.size() || position_ >= text_.size()) return here;
    const char open = text_[position_];
    if (open != '{' && open != '[') return here;
    ++position_;
    for (size_t index = 0;; ++index) {
      skipSpace();
      if (position_ >= text_.size() || text_[position_] == '}' || text_[position_] == ']')
        return here;
      std::string key = std::to_string(index);
      if (open == '{') {
        key = readString();
        skipSpace();
        ++position_;  // ':'
      }
      if (key == path[depth]) return find(path, depth + 1);
      skipValue();
      skipSpace();
      if (position_ < text_.size() && text_[position_] == ',') ++position_;
    }
  }

  void skipSpace() {
    while (position_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[position_]))) {
      if (text_[position_] == '\n') ++line_;
      ++position_;
    }
  }

  std::string readString() {
    std::string out;
    ++position_;  // opening quote
    while (position_ < text_.size() && text_[position_] != '"') {
      if (text_[position_] == '\\') out += text_[position_++];
      if (position_ < text_.size()) out += text_[position_++];
    }
    ++position_;
    // Keys in our files are plain; an escaped key is compared in its raw form.
    return out;
  }

  // Skips one value without recursion, however deep it nests.
  void skipValue() {
    skipSpace();
    if (position_ >= text_.size()) return;
    if (text_[position_] == '"') {
      readString();
      return;
    }
    if (text_[position_] == '{' || text_[position_] == '[') {
      int depth = 0;
      while (position_ < text_.size()) {
        const char c = text_[position_];
        if (c == '"') {
          readString();
          continue;
        }
        if (c == '\n') ++line_;
        if (c == '{' || c == '[') ++depth;
        if ((c == '}' || c == ']') && --depth == 0) {
          ++position_;
          return;
        }
        ++position_;
      }
      return;
    }
    while (position_ < text_.size() &&
           std::string_view(",}] \t\r\n").find(text_[position_]) == std::string_view::npos)
      ++position_;
  }

  const std::string& text_;
  size_t position_ = 0;
  int line_ = 1;
};

const char* typeName(const Json& value) {
  return value.type_name();
}

}  // namespace

JsonDocument::JsonDocument(const std::string& path) : path_(path) {
  text_ = readTextFile(path);
  try {
    root_ = Json::parse(text_);
  } catch (const Json::parse_error& e) {
    const size_t byte = std::min(e.byte > 0 ? e.byte - 1 : 0, text_.size());
    const int line = 1 + static_cast<int>(std::count(
                             text_.begin(), text_.begin() + static_cast<long>(byte), '\n'));
    std::string message = e.what();
    // Drop nlohmann's "[json.exception.parse_error.101] parse error at line L, column C: ".
    if (const size_t colon = message.find(": "); colon != std::string::npos)
      message = message.substr(colon + 2);
    throw FormatError(path, line, "invalid JSON: " + message);
  } catch (const Json::exception& e) {
    // A number too large for a double: find the first one outside strings to name its line.
    int line = 1;
    bool inString = false;
    for (size_t i = 0; i < text_.size(); ++i) {
      const char c = text_[i];
      if (c == '\n') ++line;
      if (inString) {
        if (c == '\\') ++i;
        if (c == '"') inString = false;
        continue;
      }
      if (c == '"') inString = true;
      if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '-')) continue;
      size_t end = i;
      while (end < text_.size() &&
             std::string_view("0123456789.eE+-").find(text_[end]) != std::string_view::npos)
        ++end;
      double value = 0;
      if (std::from_chars(text_.data() + i, text_.data() + end, value).ec ==
          std::errc::result_out_of_range)
        throw FormatError(path, line,
                          "number " + text_.substr(i, std::min<size_t>(end - i, 40)) +
                              " is out of the range of a double");
      i = end - 1;
    }
    throw FormatError(path, 0, std::string("invalid JSON: ") + e.what());
  }
}

int JsonDocument::lineOf(const std::string& pointer) const {
  return JsonScanner(text_).lineOf(pointerTokens(pointer));
}

void JsonDocument::fail(const std::string& pointer, const std::string& problem) const {
  throw FormatError(path_, lineOf(pointer), (pointer.empty() ? "/" : pointer) + ": " + problem);
}

const Json* JsonDocument::member(const Json& object, const std::string& pointer,
                                 const char* key) const {
  if (!object.is_object())
    fail(pointer, std::string("expected an object, found ") + typeName(object));
  const auto found = object.find(key);
  return found == object.end() ? nullptr : &*found;
}

double JsonDocument::number(const Json& value, const std::string& pointer) const {
  if (!value.is_number()) fail(pointer, std::string("expected a number, found ") + typeName(value));
  const double v = value.get<double>();
  if (!std::isfinite(v)) fail(pointer, "the number is not finite");
  return v;
}

int JsonDocument::integer(const Json& value, const std::string& pointer) const {
  if (value.is_number_unsigned()) {
    if (value.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
      fail(pointer, "the integer is too large");
    return static_cast<int>(value.get<std::uint64_t>());
  }
  if (value.is_number_integer()) {
    const std::int64_t v = value.get<std::int64_t>();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
      fail(pointer, "the integer is out of range");
    return static_cast<int>(v);
  }
  fail(pointer, std::string("expected an integer, found ") + typeName(value));
}

void JsonDocument::read(const Json& object, const std::string& pointer, const char* key,
                        double& value) const {
  if (const Json* found = member(object, pointer, key)) value = number(*found, child(pointer, key));
}

void JsonDocument::read(const Json& object, const std::string& pointer, const char* key,
                        int& value) const {
  if (const Json* found = member(object, pointer, key))
    value = integer(*found, child(pointer, key));
}

void JsonDocument::read(const Json& object, const std::string& pointer, const char* key,
                        bool& value) const {
  if (const Json* found = member(object, pointer, key)) {
    if (!found->is_boolean())
      fail(child(pointer, key), std::string("expected true or false, found ") + typeName(*found));
    value = found->get<bool>();
  }
}

void JsonDocument::read(const Json& object, const std::string& pointer, const char* key,
                        std::string& value) const {
  if (const Json* found = member(object, pointer, key)) {
    if (!found->is_string())
      fail(child(pointer, key), std::string("expected a string, found ") + typeName(*found));
    value = found->get<std::string>();
  }
}

OrderedJson meshOptionsToJson(const MeshOptions& options) {
  OrderedJson sources = OrderedJson::array();
  for (const PointSource& s : options.size.sources)
    sources.push_back(
        {{"x", s.position.x()}, {"y", s.position.y()}, {"size", s.size}, {"radius", s.radius}});
  return {{"algorithm", std::string(algorithmName(options.algorithm))},
          {"size",
           {{"automatic", options.size.automatic},
            {"hybrid", options.size.hybrid},
            {"h", options.size.h},
            {"sources", std::move(sources)}}},
          {"front",
           {{"min_apex_ratio", options.front.minApexRatio},
            {"max_apex_ratio", options.front.maxApexRatio},
            {"ball_radius", options.front.ballRadius},
            {"max_ball_doublings", options.front.maxBallDoublings},
            {"node_proximity", options.front.nodeProximity},
            {"edge_proximity", options.front.edgeProximity},
            {"existing_node_bonus", options.front.existingNodeBonus}}},
          {"partition",
           {{"leaf_triangles", options.partition.leafTriangles},
            {"empty_zone", options.partition.emptyZone}}},
          {"delaunay",
           {{"min_angle", options.delaunay.minAngle},
            {"max_area", options.delaunay.maxArea},
            {"steiner_budget", options.delaunay.steinerBudget}}},
          {"hybrid",
           {{"area_factor", options.hybrid.areaFactor},
            {"insertions_per_round", options.hybrid.insertionsPerRound},
            {"sweeps_per_round", options.hybrid.sweepsPerRound},
            {"tolerance", options.hybrid.tolerance},
            {"relaxed_after", options.hybrid.relaxedAfter},
            {"relaxation", options.hybrid.relaxation},
            {"max_rounds", options.hybrid.maxRounds}}},
          {"min_angle_guarantee", options.minAngleGuarantee},
          {"cleanup", options.cleanup},
          {"keep_boundary", options.keepBoundary},
          {"threads", options.threads}};
}

MeshOptions meshOptionsFromJson(const Json& json, const std::string& pointer,
                                const JsonDocument& document) {
  MeshOptions options;
  std::string algorithm(algorithmName(options.algorithm));
  document.read(json, pointer, "algorithm", algorithm);
  const auto parsed = parseAlgorithm(algorithm);
  if (!parsed) document.fail(child(pointer, "algorithm"), "unknown algorithm '" + algorithm + "'");
  options.algorithm = *parsed;
  if (const Json* size = document.member(json, pointer, "size")) {
    const std::string at = child(pointer, "size");
    document.read(*size, at, "automatic", options.size.automatic);
    document.read(*size, at, "hybrid", options.size.hybrid);
    document.read(*size, at, "h", options.size.h);
    if (const Json* sources = document.member(*size, at, "sources")) {
      const std::string list = child(at, "sources");
      if (!sources->is_array()) document.fail(list, "expected an array");
      for (size_t i = 0; i < sources->size(); ++i) {
        const std::string item = child(list, i);
        PointSource source;
        double x = source.position.x(), y = source.position.y();
        document.read((*sources)[i], item, "x", x);
        document.read((*sources)[i], item, "y", y);
        source.position = Vec2(x, y);
        document.read((*sources)[i], item, "size", source.size);
        document.read((*sources)[i], item, "radius", source.radius);
        options.size.sources.push_back(source);
      }
    }
  }
  if (const Json* front = document.member(json, pointer, "front")) {
    const std::string at = child(pointer, "front");
    FrontOptions& f = options.front;
    document.read(*front, at, "min_apex_ratio", f.minApexRatio);
    document.read(*front, at, "max_apex_ratio", f.maxApexRatio);
    document.read(*front, at, "ball_radius", f.ballRadius);
    document.read(*front, at, "max_ball_doublings", f.maxBallDoublings);
    document.read(*front, at, "node_proximity", f.nodeProximity);
    document.read(*front, at, "edge_proximity", f.edgeProximity);
    document.read(*front, at, "existing_node_bonus", f.existingNodeBonus);
  }
  if (const Json* partition = document.member(json, pointer, "partition")) {
    const std::string at = child(pointer, "partition");
    document.read(*partition, at, "leaf_triangles", options.partition.leafTriangles);
    document.read(*partition, at, "empty_zone", options.partition.emptyZone);
  }
  if (const Json* delaunay = document.member(json, pointer, "delaunay")) {
    const std::string at = child(pointer, "delaunay");
    document.read(*delaunay, at, "min_angle", options.delaunay.minAngle);
    document.read(*delaunay, at, "max_area", options.delaunay.maxArea);
    double budget = static_cast<double>(options.delaunay.steinerBudget);
    document.read(*delaunay, at, "steiner_budget", budget);
    if (budget != std::floor(budget) || std::abs(budget) > 9e15)
      document.fail(child(at, "steiner_budget"), "expected an integer count");
    options.delaunay.steinerBudget = static_cast<std::int64_t>(budget);
  }
  if (const Json* hybrid = document.member(json, pointer, "hybrid")) {
    const std::string at = child(pointer, "hybrid");
    HybridOptions& h = options.hybrid;
    document.read(*hybrid, at, "area_factor", h.areaFactor);
    document.read(*hybrid, at, "insertions_per_round", h.insertionsPerRound);
    document.read(*hybrid, at, "sweeps_per_round", h.sweepsPerRound);
    document.read(*hybrid, at, "tolerance", h.tolerance);
    document.read(*hybrid, at, "relaxed_after", h.relaxedAfter);
    document.read(*hybrid, at, "relaxation", h.relaxation);
    document.read(*hybrid, at, "max_rounds", h.maxRounds);
  }
  document.read(json, pointer, "min_angle_guarantee", options.minAngleGuarantee);
  document.read(json, pointer, "cleanup", options.cleanup);
  document.read(json, pointer, "keep_boundary", options.keepBoundary);
  document.read(json, pointer, "threads", options.threads);
  const std::vector<OptionProblem> problems = optionProblems(options, true);
  if (!problems.empty())
    document.fail(pointer + "/" + problems.front().option, problems.front().message);
  return options;
}

namespace {

const Json& requireMember(const JsonDocument& doc, const Json& object, const std::string& pointer,
                          const char* key) {
  const Json* found = doc.member(object, pointer, key);
  if (!found) doc.fail(pointer, std::string("\"") + key + "\" is missing");
  return *found;
}

const Json& requireArray(const JsonDocument& doc, const Json& value, const std::string& pointer,
                         size_t size = 0) {
  if (!value.is_array())
    doc.fail(pointer, std::string("expected an array, found ") + typeName(value));
  if (size > 0 && value.size() != size)
    doc.fail(pointer, "expected " + std::to_string(size) + " entries, found " +
                          std::to_string(value.size()));
  return value;
}

Vec2 readPair(const JsonDocument& doc, const Json& value, const std::string& pointer) {
  requireArray(doc, value, pointer, 2);
  return Vec2(doc.number(value[0], child(pointer, size_t(0))),
              doc.number(value[1], child(pointer, size_t(1))));
}

int readIndex(const JsonDocument& doc, const Json& value, const std::string& pointer, int count,
              const char* what) {
  const int index = doc.integer(value, pointer);
  if (index < 0 || index >= count)
    doc.fail(pointer, std::string(what) + " " + std::to_string(index) +
                          " does not exist (there are " + std::to_string(count) + ")");
  return index;
}

Domain readDomain(const JsonDocument& doc, const Json& json, const std::string& at) {
  Domain domain;
  if (const Json* vertices = doc.member(json, at, "vertices")) {
    const std::string list = child(at, "vertices");
    requireArray(doc, *vertices, list);
    for (size_t i = 0; i < vertices->size(); ++i) {
      const std::string item = child(list, i);
      const Json& v = (*vertices)[i];
      DomainVertex vertex;
      const double x = doc.number(requireMember(doc, v, item, "x"), child(item, "x"));
      const double y = doc.number(requireMember(doc, v, item, "y"), child(item, "y"));
      vertex.position = Vec2(x, y);
      doc.read(v, item, "size", vertex.targetSize);
      if (vertex.targetSize < 0) doc.fail(child(item, "size"), "a target size cannot be negative");
      doc.read(v, item, "marker", vertex.marker);
      domain.vertices.push_back(vertex);
    }
  }
  const int n = static_cast<int>(domain.vertices.size());
  if (const Json* segments = doc.member(json, at, "segments")) {
    const std::string list = child(at, "segments");
    requireArray(doc, *segments, list);
    for (size_t i = 0; i < segments->size(); ++i) {
      const std::string item = child(list, i);
      const Json& s = (*segments)[i];
      Segment segment;
      segment.a = readIndex(doc, requireMember(doc, s, item, "a"), child(item, "a"), n, "vertex");
      segment.b = readIndex(doc, requireMember(doc, s, item, "b"), child(item, "b"), n, "vertex");
      doc.read(s, item, "marker", segment.marker);
      domain.segments.push_back(segment);
    }
  }
  if (const Json* holes = doc.member(json, at, "holes")) {
    const std::string list = child(at, "holes");
    requireArray(doc, *holes, list);
    for (size_t i = 0; i < holes->size(); ++i)
      domain.holes.push_back(readPair(doc, (*holes)[i], child(list, i)));
  }
  if (const Json* regions = doc.member(json, at, "regions")) {
    const std::string list = child(at, "regions");
    requireArray(doc, *regions, list);
    for (size_t i = 0; i < regions->size(); ++i) {
      const std::string item = child(list, i);
      const Json& r = (*regions)[i];
      Region region;
      const double x = doc.number(requireMember(doc, r, item, "x"), child(item, "x"));
      const double y = doc.number(requireMember(doc, r, item, "y"), child(item, "y"));
      region.point = Vec2(x, y);
      doc.read(r, item, "attribute", region.attribute);
      doc.read(r, item, "maxArea", region.maxArea);
      domain.regions.push_back(region);
    }
  }
  return domain;
}

TriMesh readMesh(const JsonDocument& doc, const Json& json, const std::string& at) {
  ElementLists lists;
  const std::string pointsAt = child(at, "points");
  const Json& points = requireArray(doc, requireMember(doc, json, at, "points"), pointsAt);
  for (size_t i = 0; i < points.size(); ++i)
    lists.points.push_back(readPair(doc, points[i], child(pointsAt, i)));
  const int n = static_cast<int>(lists.points.size());

  const std::string trianglesAt = child(at, "triangles");
  const Json& triangles = requireArray(doc, requireMember(doc, json, at, "triangles"), trianglesAt);
  for (size_t t = 0; t < triangles.size(); ++t) {
    const std::string item = child(trianglesAt, t);
    requireArray(doc, triangles[t], item, 3);
    Triangle tri;
    for (size_t c = 0; c < 3; ++c)
      tri[c] = readIndex(doc, triangles[t][c], child(item, c), n, "point");
    lists.triangles.push_back(tri);
  }
  lists.triangleTags.assign(lists.triangles.size(), 0);
  if (const Json* tags = doc.member(json, at, "tags")) {
    const std::string tagsAt = child(at, "tags");
    if (!tags->is_array() || tags->size() != lists.triangles.size())
      doc.fail(tagsAt, "expected an array of one tag per triangle (" +
                           std::to_string(lists.triangles.size()) + ")");
    for (size_t t = 0; t < tags->size(); ++t)
      lists.triangleTags[t] = doc.integer((*tags)[t], child(tagsAt, t));
  }
  if (const Json* segments = doc.member(json, at, "segments")) {
    const std::string segmentsAt = child(at, "segments");
    requireArray(doc, *segments, segmentsAt);
    for (size_t s = 0; s < segments->size(); ++s) {
      const std::string item = child(segmentsAt, s);
      requireArray(doc, (*segments)[s], item, 3);
      Segment segment;
      segment.a = readIndex(doc, (*segments)[s][0], child(item, size_t(0)), n, "point");
      segment.b = readIndex(doc, (*segments)[s][1], child(item, size_t(1)), n, "point");
      segment.marker = doc.integer((*segments)[s][2], child(item, size_t(2)));
      lists.segments.push_back(segment);
    }
  }
  return assembleMesh(lists, [&](const ElementError& e) {
    const std::string list = e.kind == ElementError::Kind::LineElement ? "segments" : "triangles";
    const std::string pointer = child(child(at, list), static_cast<size_t>(e.index));
    std::string problem = pointer + ": " + e.problem;
    if (e.other >= 0)
      problem += " (the other is " + child(child(at, list), static_cast<size_t>(e.other)) + ")";
    return FormatError(doc.path(), doc.lineOf(pointer), problem);
  });
}

void checkFinite(const std::string& path, const Vec2& p, const std::string& what) {
  if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
    throw FormatError(path, 0, what + " has a coordinate that is not finite");
}

}  // namespace

Project readProject(const std::string& path) {
  const JsonDocument doc(path);
  const Json& root = doc.root();
  if (!root.is_object())
    doc.fail("", std::string("expected a JSON object, found ") + typeName(root));
  std::string format;
  doc.read(root, "", "format", format);
  if (format != kFormatName)
    doc.fail(format.empty() ? "" : "/format",
             std::string("not a FrontMesh project (expected \"format\": \"") + kFormatName + "\")");
  int version = 0;
  doc.read(root, "", "version", version);
  if (version < 1) doc.fail("/version", "missing or invalid format version");
  if (version > kProjectFormatVersion)
    doc.fail("/version", "written by a newer FrontMesh (format version " + std::to_string(version) +
                             "); this one reads up to version " +
                             std::to_string(kProjectFormatVersion));

  Project project;
  if (const Json* domain = doc.member(root, "", "domain"))
    project.domain = readDomain(doc, *domain, "/domain");
  if (const Json* options = doc.member(root, "", "options"))
    project.options = meshOptionsFromJson(*options, "/options", doc);
  if (const Json* mesh = doc.member(root, "", "mesh")) {
    if (!mesh->is_null()) project.mesh = readMesh(doc, *mesh, "/mesh");
  }
  if (project.mesh && !doc.member(root, "", "domain"))
    project.domain = boundaryDomain(*project.mesh);
  return project;
}

void writeProject(const std::string& path, const Project& project, int threads) {
  const Domain& domain = project.domain;
  for (size_t i = 0; i < domain.vertices.size(); ++i) {
    checkFinite(path, domain.vertices[i].position, "domain vertex " + std::to_string(i));
    if (!std::isfinite(domain.vertices[i].targetSize))
      throw FormatError(path, 0,
                        "domain vertex " + std::to_string(i) + " has a size that is not finite");
  }
  for (const Vec2& h : domain.holes) checkFinite(path, h, "a hole point");
  for (const Region& r : domain.regions) {
    checkFinite(path, r.point, "a region point");
    checkFinite(path, Vec2(r.attribute, r.maxArea), "a region's attribute or maximum area");
  }
  if (project.mesh)
    for (size_t i = 0; i < project.mesh->points.size(); ++i)
      checkFinite(path, project.mesh->points[i], "mesh point " + std::to_string(i));

  TextWriter out;
  out << "{\n  \"format\": \"" << kFormatName << "\",\n  \"version\": " << kProjectFormatVersion
      << ",\n  \"domain\": {\n    \"vertices\": [";
  const char* separator = "\n      ";
  for (const DomainVertex& v : domain.vertices) {
    out << separator << "{\"x\": " << v.position.x() << ", \"y\": " << v.position.y()
        << ", \"size\": " << v.targetSize << ", \"marker\": " << v.marker << "}";
    separator = ",\n      ";
  }
  out << (domain.vertices.empty() ? "" : "\n    ") << "],\n    \"segments\": [";
  separator = "\n      ";
  for (const Segment& s : domain.segments) {
    out << separator << "{\"a\": " << s.a << ", \"b\": " << s.b << ", \"marker\": " << s.marker
        << "}";
    separator = ",\n      ";
  }
  out << (domain.segments.empty() ? "" : "\n    ") << "],\n    \"holes\": [";
  separator = "\n      ";
  for (const Vec2& h : domain.holes) {
    out << separator << '[' << h.x() << ", " << h.y() << ']';
    separator = ",\n      ";
  }
  out << (domain.holes.empty() ? "" : "\n    ") << "],\n    \"regions\": [";
  separator = "\n      ";
  for (const Region& r : domain.regions) {
    out << separator << "{\"x\": " << r.point.x() << ", \"y\": " << r.point.y()
        << ", \"attribute\": " << r.attribute << ", \"maxArea\": " << r.maxArea << "}";
    separator = ",\n      ";
  }
  out << (domain.regions.empty() ? "" : "\n    ") << "]\n  },\n  \"options\": ";
  std::string options = meshOptionsToJson(project.options).dump(2);
  for (size_t i = 0; (i = options.find('\n', i)) != std::string::npos; i += 3)
    options.insert(i + 1, "  ");
  out << options;
  TextPieces file(threads);
  file.out() << out.text();
  if (project.mesh) {
    const TriMesh& mesh = *project.mesh;
    auto separatorOf = [](size_t k) { return k == 0 ? "\n      " : ",\n      "; };
    file.out() << ",\n  \"mesh\": {\n    \"points\": [";
    file.formatEach(mesh.points.size(), [&](TextWriter& chunk, size_t begin, size_t end) {
      chunk.reserve((end - begin) * 56);
      for (size_t k = begin; k < end; ++k)
        chunk << separatorOf(k) << '[' << mesh.points[k].x() << ", " << mesh.points[k].y() << ']';
    });
    file.out() << (mesh.points.empty() ? "" : "\n    ") << "],\n    \"triangles\": [";
    file.formatEach(mesh.triangles.size(), [&](TextWriter& chunk, size_t begin, size_t end) {
      chunk.reserve((end - begin) * 40);
      for (size_t k = begin; k < end; ++k) {
        const Triangle& t = mesh.triangles[k];
        chunk << separatorOf(k) << '[' << t[0] << ", " << t[1] << ", " << t[2] << ']';
      }
    });
    file.out() << (mesh.triangles.empty() ? "" : "\n    ") << "],\n    \"tags\": [";
    // 32 to a line: a big mesh's tags stay far below the readers' longest line.
    file.formatEach(mesh.triangles.size(), [&](TextWriter& chunk, size_t begin, size_t end) {
      chunk.reserve((end - begin) * 8);
      for (size_t t = begin; t < end; ++t)
        chunk << (t == 0        ? ""
                  : t % 32 == 0 ? ",\n      "
                                : ", ")
              << (t < mesh.tags.size() ? mesh.tags[t] : 0);
    });
    TextWriter& tail = file.out();
    tail << "],\n    \"segments\": [";
    separator = "\n      ";
    for (const Segment& s : mesh.segments) {
      tail << separator << '[' << s.a << ", " << s.b << ", " << s.marker << ']';
      separator = ",\n      ";
    }
    tail << (mesh.segments.empty() ? "" : "\n    ") << "]\n  }";
  }
  file.out() << "\n}\n";
  file.save(path);
}

}  // namespace fm
