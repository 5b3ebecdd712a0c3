#pragma once

#include <set>
#include <vector>

namespace fm::ui {

// The selected vertices, segments and hole points of the domain being edited (by id).
struct DomainSelection {
  std::set<int> vertices;
  std::set<int> segments;
  std::set<int> holes;

  bool empty() const { return vertices.empty() && segments.empty() && holes.empty(); }
  void clear() {
    vertices.clear();
    segments.clear();
    holes.clear();
  }
  std::vector<int> vertexList() const { return {vertices.begin(), vertices.end()}; }
  std::vector<int> segmentList() const { return {segments.begin(), segments.end()}; }
  std::vector<int> holeList() const { return {holes.begin(), holes.end()}; }
  bool operator==(const DomainSelection&) const = default;
};

}  // namespace fm::ui
