#include "core/mesh/vertex_fan.h"

namespace fm {

int cornerOf(const Triangle& t, int v) {
  return t[0] == v ? 0 : t[1] == v ? 1 : t[2] == v ? 2 : -1;
}

void collectVertexFan(const TriMesh& mesh, int v, int start, std::vector<int>& fan) {
  fan.clear();
  if (start < 0) return;
  // Turn clockwise to the first triangle of an open fan (or all the way round a closed one).
  int first = start;
  for (;;) {
    const int k = cornerOf(mesh.triangle(first), v);
    const int previous =
        mesh.neighbours[static_cast<size_t>(first)][static_cast<size_t>((k + 2) % 3)];
    if (previous < 0 || previous == start) break;
    first = previous;
  }
  int t = first;
  do {
    fan.push_back(t);
    const int k = cornerOf(mesh.triangle(t), v);
    t = mesh.neighbours[static_cast<size_t>(t)][static_cast<size_t>((k + 1) % 3)];
  } while (t >= 0 && t != first);
}

}  // namespace fm
