// Times verifyTopology() on structured meshes up to 4M triangles: the median of several runs.
//   bench_verify_topology [runs]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/mesh/verify_topology.h"

using namespace fm;

namespace {

// n x n cells over [0, n]^2, each split by a diagonal.
TriMesh gridMesh(int n) {
  TriMesh mesh;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) mesh.addPoint({double(i), double(j)});
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      mesh.addTriangle(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      mesh.addTriangle(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  }
  return mesh;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  std::printf("%12s %10s %10s\n", "triangles", "seconds", "ok");
  for (int n : {100, 316, 1000, 1415}) {
    const TriMesh mesh = gridMesh(n);
    Domain domain;
    domain.addLoop({{0, 0}, {double(n), 0}, {double(n), double(n)}, {0, double(n)}});
    std::vector<double> times;
    bool ok = true;
    for (int r = 0; r < runs; ++r) {
      const auto start = std::chrono::steady_clock::now();
      ok = verifyTopology(mesh, domain).ok() && ok;
      times.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(times.begin(), times.end());
    std::printf("%12d %10.3f %10s\n", mesh.numTriangles(), times[times.size() / 2],
                ok ? "yes" : "NO");
  }
  std::printf("median of %d runs\n", runs);
  return 0;
}
