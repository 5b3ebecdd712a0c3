#include "core/io/step_trace.h"

#include <climits>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "core/io/format_error.h"

namespace fm {

namespace {

using json = nlohmann::ordered_json;

json point(const Vec2& p) {
  return json::array({p.x(), p.y()});
}

json edgeList(const std::vector<DirectedEdge>& edges) {
  json out = json::array();
  for (const auto& [a, b] : edges) out.push_back(json::array({a, b}));
  return out;
}

constexpr const char* kFormat = "frontmesh-af-trace";
constexpr int kVersion = 1;

}  // namespace

std::optional<Verdict> parseVerdict(std::string_view name) {
  for (Verdict v : {Verdict::Accepted, Verdict::CrossesFront, Verdict::Inverted,
                    Verdict::ContainsNode, Verdict::TooCloseToFront, Verdict::TooCloseToNode,
                    Verdict::LowerScore, Verdict::IsBaseVertex, Verdict::OutsideWall})
    if (name == verdictName(v)) return v;
  return std::nullopt;
}

std::string frontStepLine(const FrontStep& s) {
  json candidates = json::array();
  for (const Candidate& c : s.candidates)
    candidates.push_back({{"vertex", c.vertex},
                          {"x", c.position.x()},
                          {"y", c.position.y()},
                          {"verdict", verdictName(c.verdict)},
                          {"score", c.score}});
  const json line = {{"step", s.step},
                     {"base", json::array({s.base.first, s.base.second})},
                     {"opt", point(s.opt)},
                     {"radii", s.radii},
                     {"candidates", std::move(candidates)},
                     {"chosen", s.chosen},
                     {"chosen_xy", point(s.apex)},
                     {"new_vertex", s.newVertex},
                     {"fallback", s.fallback},
                     {"triangle", s.triangle},
                     {"removed", edgeList(s.removed)},
                     {"added", edgeList(s.added)},
                     {"front_size", s.frontSize}};
  return line.dump();
}

void StepTraceWriter::writeHeader(const std::vector<Vec2>& points,
                                  const std::vector<DirectedEdge>& front) {
  json pts = json::array();
  for (const Vec2& p : points) pts.push_back(point(p));
  const json header = {{"format", kFormat},
                       {"version", kVersion},
                       {"points", std::move(pts)},
                       {"front", edgeList(front)}};
  out_ << header.dump() << '\n';
}

void StepTraceWriter::write(const StepEvent& event) {
  if (const auto* step = std::get_if<FrontStep>(&event)) {
    out_ << frontStepLine(*step) << '\n';
  } else if (const auto* error = std::get_if<OperationError>(&event)) {
    const json line = {{"error", error->message},
                       {"kind", operationErrorKindName(error->kind)},
                       {"where", point(error->where)},
                       {"vertices", error->vertices}};
    out_ << line.dump() << '\n';
  }
}

StepTrace readStepTrace(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FormatError(path, 0, "cannot open the trace for reading");
  StepTrace trace;
  std::string text;
  int lineNumber = 0;
  bool header = false;
  // JSON numbers as integers: a float, or an integer out of range, is an error (nlohmann's own
  // conversion of 6e124 to int is undefined behaviour).
  auto wide = [&](const json& v) -> std::int64_t {
    if (!v.is_number_integer() ||
        (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX)))
      throw FormatError(path, lineNumber, "expected an integer, not " + v.dump());
    return v.get<std::int64_t>();
  };
  auto integer = [&](const json& v) -> int {
    const std::int64_t x = wide(v);
    if (x < INT_MIN || x > INT_MAX)
      throw FormatError(path, lineNumber, "integer " + v.dump() + " is out of range");
    return static_cast<int>(x);
  };
  auto edges = [&](const json& j) {
    std::vector<DirectedEdge> out;
    for (const json& e : j) out.emplace_back(integer(e.at(0)), integer(e.at(1)));
    return out;
  };
  while (std::getline(in, text)) {
    ++lineNumber;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      const json line = json::parse(text);
      if (!line.is_object()) throw FormatError(path, lineNumber, "a trace line must be an object");
      if (!header) {
        if (line.value("format", "") != kFormat)
          throw FormatError(path, lineNumber,
                            std::string("the first line must be the \"") + kFormat + "\" header");
        if (integer(line.at("version")) != kVersion)
          throw FormatError(path, lineNumber, "unsupported trace version");
        for (const json& p : line.at("points"))
          trace.points.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
        trace.front = edges(line.at("front"));
        header = true;
        continue;
      }
      if (trace.error) throw FormatError(path, lineNumber, "a line after the error line");
      if (line.contains("error")) {
        OperationError error;
        error.message = line.at("error").get<std::string>();
        const std::string kind = line.value("kind", std::string());
        error.kind = OperationError::Kind::NoValidTriangle;  // traces before kinds: a broken front
        for (int k = 0; k <= static_cast<int>(OperationError::Kind::BudgetExhausted); ++k)
          if (kind == operationErrorKindName(static_cast<OperationError::Kind>(k)))
            error.kind = static_cast<OperationError::Kind>(k);
        error.where =
            Vec2(line.at("where").at(0).get<double>(), line.at("where").at(1).get<double>());
        for (const json& v : line.at("vertices")) error.vertices.push_back(integer(v));
        trace.error = std::move(error);
        continue;
      }
      FrontStep s;
      s.step = wide(line.at("step"));
      if (s.step != static_cast<std::int64_t>(trace.steps.size()))
        throw FormatError(path, lineNumber,
                          "step " + std::to_string(s.step) + " where step " +
                              std::to_string(trace.steps.size()) + " was expected");
      s.base = {integer(line.at("base").at(0)), integer(line.at("base").at(1))};
      s.opt = Vec2(line.at("opt").at(0).get<double>(), line.at("opt").at(1).get<double>());
      s.radii = line.at("radii").get<std::vector<double>>();
      for (const json& c : line.at("candidates")) {
        const auto verdict = parseVerdict(c.at("verdict").get<std::string>());
        if (!verdict)
          throw FormatError(path, lineNumber,
                            "unknown verdict \"" + c.at("verdict").get<std::string>() + "\"");
        s.candidates.push_back({integer(c.at("vertex")),
                                Vec2(c.at("x").get<double>(), c.at("y").get<double>()), *verdict,
                                c.at("score").get<double>()});
      }
      s.chosen = integer(line.at("chosen"));
      s.apex =
          Vec2(line.at("chosen_xy").at(0).get<double>(), line.at("chosen_xy").at(1).get<double>());
      s.newVertex = line.at("new_vertex").get<bool>();
      s.fallback = line.value("fallback", false);
      for (size_t k = 0; k < 3; ++k) s.triangle[k] = integer(line.at("triangle").at(k));
      s.removed = edges(line.at("removed"));
      s.added = edges(line.at("added"));
      if (const auto f = line.find("front_size"); f != line.end()) s.frontSize = wide(*f);
      trace.steps.push_back(std::move(s));
    } catch (const json::exception& e) {
      throw FormatError(path, lineNumber, std::string("malformed trace line: ") + e.what());
    }
  }
  if (!header) throw FormatError(path, lineNumber, "empty trace: no header line");
  return trace;
}

}  // namespace fm
