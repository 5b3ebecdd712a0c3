#include "core/refine/refine_marks.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "core/quality/triangle_quality.h"

namespace fm {

namespace {

const Vec2& corner(const TriMesh& mesh, int t, int k) {
  return mesh.point(mesh.triangle(t)[static_cast<size_t>(k)]);
}

// Comma-separated finite numbers; throws naming the text when one is not.
std::vector<double> numbers(std::string_view list, std::string_view rule) {
  std::vector<double> values;
  while (true) {
    const size_t comma = list.find(',');
    const std::string_view part = list.substr(0, comma);
    double v = 0.0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || error != std::errc() || end != part.data() + part.size() ||
        !std::isfinite(v))
      throw std::invalid_argument("the mark '" + std::string(rule) + "' has '" + std::string(part) +
                                  "' where a number should be");
    values.push_back(v);
    if (comma == std::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
  return values;
}

}  // namespace

std::vector<char> marksBelowQuality(const TriMesh& mesh, double radiusRatioBound) {
  std::vector<char> marks(mesh.triangles.size(), 0);
  for (int t = 0; t < mesh.numTriangles(); ++t)
    marks[static_cast<size_t>(t)] =
        radiusRatio(corner(mesh, t, 0), corner(mesh, t, 1), corner(mesh, t, 2)) < radiusRatioBound;
  return marks;
}

std::vector<char> marksBelowAngle(const TriMesh& mesh, double degrees) {
  std::vector<char> marks(mesh.triangles.size(), 0);
  for (int t = 0; t < mesh.numTriangles(); ++t)
    marks[static_cast<size_t>(t)] =
        minAngleDegrees(corner(mesh, t, 0), corner(mesh, t, 1), corner(mesh, t, 2)) < degrees;
  return marks;
}

std::vector<char> marksInBox(const TriMesh& mesh, const BBox& box) {
  std::vector<char> marks(mesh.triangles.size(), 0);
  for (int t = 0; t < mesh.numTriangles(); ++t)
    marks[static_cast<size_t>(t)] =
        box.contains((corner(mesh, t, 0) + corner(mesh, t, 1) + corner(mesh, t, 2)) / 3.0);
  return marks;
}

std::vector<char> marksOfTriangles(const TriMesh& mesh, const std::vector<int>& ids) {
  std::vector<char> marks(mesh.triangles.size(), 0);
  for (int id : ids) {
    if (id < 0 || id >= mesh.numTriangles())
      throw std::invalid_argument("triangle " + std::to_string(id) +
                                  " is not in the mesh, whose triangles are 0 to " +
                                  std::to_string(mesh.numTriangles() - 1));
    marks[static_cast<size_t>(id)] = 1;
  }
  return marks;
}

MarkRule parseMarkRule(std::string_view text) {
  MarkRule rule;
  auto after = [&](std::string_view prefix) {
    return text.substr(0, prefix.size()) == prefix ? text.substr(prefix.size())
                                                   : std::string_view();
  };
  if (const std::string_view rest = after("quality<"); !rest.empty()) {
    rule.kind = MarkRule::Kind::Quality;
    const std::vector<double> v = numbers(rest, text);
    if (v.size() != 1 || !(v[0] > 0 && v[0] <= 1))
      throw std::invalid_argument("the mark '" + std::string(text) +
                                  "' needs one radius ratio above 0 and at most 1");
    rule.threshold = v[0];
  } else if (const std::string_view angle = after("angle<"); !angle.empty()) {
    rule.kind = MarkRule::Kind::Angle;
    const std::vector<double> v = numbers(angle, text);
    if (v.size() != 1 || !(v[0] > 0 && v[0] <= 60))
      throw std::invalid_argument("the mark '" + std::string(text) +
                                  "' needs one angle above 0 and at most 60 degrees");
    rule.threshold = v[0];
  } else if (const std::string_view box = after("box:"); !box.empty()) {
    rule.kind = MarkRule::Kind::Box;
    const std::vector<double> v = numbers(box, text);
    if (v.size() != 4 || !(v[0] <= v[2] && v[1] <= v[3]))
      throw std::invalid_argument("the mark '" + std::string(text) +
                                  "' needs four numbers x0,y0,x1,y1 with x0 <= x1 and y0 <= y1");
    rule.box.extend(Vec2(v[0], v[1]));
    rule.box.extend(Vec2(v[2], v[3]));
  } else if (const std::string_view ids = after("ids:"); !ids.empty()) {
    rule.kind = MarkRule::Kind::Ids;
    for (double v : numbers(ids, text)) {
      if (v != std::floor(v) || v < 0 || v > 2e9)
        throw std::invalid_argument("the mark '" + std::string(text) +
                                    "' needs triangle ids, whole numbers from 0");
      rule.ids.push_back(static_cast<int>(v));
    }
  } else {
    throw std::invalid_argument("unknown mark '" + std::string(text) +
                                "': use quality<T, angle<D, box:x0,y0,x1,y1 or ids:i,j,...");
  }
  return rule;
}

std::vector<char> applyMarkRule(const TriMesh& mesh, const MarkRule& rule) {
  switch (rule.kind) {
    case MarkRule::Kind::Quality:
      return marksBelowQuality(mesh, rule.threshold);
    case MarkRule::Kind::Angle:
      return marksBelowAngle(mesh, rule.threshold);
    case MarkRule::Kind::Box:
      return marksInBox(mesh, rule.box);
    case MarkRule::Kind::Ids:
      return marksOfTriangles(mesh, rule.ids);
  }
  return {};
}

}  // namespace fm
