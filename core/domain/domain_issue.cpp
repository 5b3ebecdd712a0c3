#include "core/domain/domain_issue.h"

#include <charconv>
#include <cmath>

namespace fm {

std::string formatIdList(const std::vector<int>& ids, int base) {
  constexpr size_t kShown = 8;
  std::string text;
  const size_t shown = ids.size() > kShown ? kShown - 1 : ids.size();
  for (size_t i = 0; i < shown; ++i) {
    if (i > 0) text += (i + 1 == shown && shown == ids.size()) ? " and " : ", ";
    text += std::to_string(ids[i] + base);
  }
  if (shown < ids.size()) text += " and " + std::to_string(ids.size() - shown) + " more";
  return text;
}

namespace {

std::string pluralIds(const char* singular, const char* pluralForm, const std::vector<int>& ids,
                      int base) {
  return std::string(ids.size() == 1 ? singular : pluralForm) + " " + formatIdList(ids, base);
}

}  // namespace

std::string formatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string formatPoint(const Vec2& p) {
  std::string text = "(";
  text.append(formatNumber(p.x())).append(", ").append(formatNumber(p.y())).append(")");
  return text;
}

std::string DomainIssue::message(int idBase) const {
  using K = Kind;
  auto first = [idBase](const std::vector<int>& ids) {
    return std::to_string(ids.empty() ? -1 : ids.front() + idBase);
  };
  auto plural = [idBase](const char* singular, const char* pluralForm,
                         const std::vector<int>& ids) {
    return pluralIds(singular, pluralForm, ids, idBase);
  };
  const std::string at = formatPoint(point);
  // What a point id refers to: a hole or a region point.
  const std::string pointName =
      !holes.empty() ? "hole " + first(holes) : "region " + first(regions);
  std::string text;
  switch (kind) {
    case K::InvalidCoordinate:
      text = (!vertices.empty() ? "vertex " + first(vertices) : pointName) +
             " has a coordinate that is not a finite number " + at;
      break;
    case K::InvalidIndex:
      text = "segment " + first(segments) + " refers to " + plural("vertex", "vertices", vertices) +
             ", which does not exist";
      break;
    case K::ZeroLengthSegment:
      text = "segment " + first(segments) + " has zero length at " + at;
      break;
    case K::DuplicateVertex:
      text = plural("vertex", "vertices", vertices) + " coincide at " + at;
      break;
    case K::CrossingSegments:
      text = plural("segment", "segments", segments) + " cross at " + at;
      break;
    case K::OverlappingSegments:
      text = plural("segment", "segments", segments) + " overlap at " + at;
      break;
    case K::VertexOnSegment:
      text = "vertex " + first(vertices) + " lies on segment " + first(segments) + " at " + at;
      break;
    case K::OpenLoop:
      text = plural("segment", "segments", segments) +
             (segments.size() == 1 ? " is an open chain" : " form an open chain") +
             " outside the meshed region";
      if (!vertices.empty())
        text += ", with an end at vertex " + first(vertices) + " " + at;
      else
        text += " at " + at;
      break;
    case K::HoleOutsideDomain:
      text = pointName + " at " + at + " lies outside the domain";
      break;
    case K::HoleOnSegment:
      text = pointName + " at " + at + " lies on segment " + first(segments);
      break;
    case K::InvalidTargetSize:
      text = "vertex " + first(vertices) + " at " + at + " has an invalid target size";
      break;
    case K::EmptyDomain:
      text = "nothing to mesh";
      break;
    case K::IsolatedVertex:
      text = "vertex " + first(vertices) + " at " + at + " is on no segment";
      break;
    case K::RegionOutsideDomain:
      text = pointName + " at " + at + " lies outside the meshed region";
      break;
    case K::SmallAngle:
      text = plural("segment", "segments", segments) + " meet at a sharp angle at vertex " +
             first(vertices) + " " + at;
      break;
    case K::VertexNearSegment:
      text = "vertex " + first(vertices) + " at " + at + " is very close to segment " +
             first(segments);
      break;
    case K::SegmentLengthJump:
      text = "segment " + first(segments) + " is much longer than segment " +
             (segments.size() > 1 ? std::to_string(segments[1] + idBase) : std::string("?")) +
             ", which it meets at vertex " + first(vertices) + " " + at;
      break;
  }
  if (!detail.empty()) text += "; " + detail;
  return text;
}

const char* issueKindName(DomainIssue::Kind kind) {
  using K = DomainIssue::Kind;
  switch (kind) {
    case K::InvalidCoordinate:
      return "invalid_coordinate";
    case K::InvalidIndex:
      return "invalid_index";
    case K::ZeroLengthSegment:
      return "zero_length_segment";
    case K::DuplicateVertex:
      return "duplicate_vertex";
    case K::CrossingSegments:
      return "crossing_segments";
    case K::OverlappingSegments:
      return "overlapping_segments";
    case K::VertexOnSegment:
      return "vertex_on_segment";
    case K::OpenLoop:
      return "open_loop";
    case K::HoleOutsideDomain:
      return "hole_outside_domain";
    case K::HoleOnSegment:
      return "hole_on_segment";
    case K::InvalidTargetSize:
      return "invalid_target_size";
    case K::EmptyDomain:
      return "empty_domain";
    case K::IsolatedVertex:
      return "isolated_vertex";
    case K::RegionOutsideDomain:
      return "region_outside_domain";
    case K::SmallAngle:
      return "small_angle";
    case K::VertexNearSegment:
      return "vertex_near_segment";
    case K::SegmentLengthJump:
      return "segment_length_jump";
  }
  return "unknown";
}

const char* severityName(DomainIssue::Severity severity) {
  return severity == DomainIssue::Severity::Error ? "error" : "warning";
}

}  // namespace fm
