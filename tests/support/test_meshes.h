#pragma once

// Small mesh generators for the tests and benchmarks: structured and near-equilateral meshes of
// a rectangle, holes, an interior constraint, and jitter of the interior vertices. Header-only,
// deterministic for a given seed.

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/geometry/predicates.h"
#include "core/io/mesh_assembly.h"
#include "core/mesh/tri_mesh.h"
#include "core/mesh/verify_topology.h"

namespace fm::test {

// Makes every edge with one triangle a segment (marker `marker`) and rebuilds the adjacency.
inline void addBoundarySegments(TriMesh& mesh, int marker = 1) {
  mesh.buildAdjacency();
  for (int t = 0; t < mesh.numTriangles(); ++t)
    for (int i = 0; i < 3; ++i)
      if (mesh.neighbours[static_cast<size_t>(t)][static_cast<size_t>(i)] < 0) {
        const Triangle& tri = mesh.triangle(t);
        mesh.segments.push_back({tri[(i + 1) % 3], tri[(i + 2) % 3], marker});
      }
  mesh.buildAdjacency();
}

// An nx-by-ny grid of squares over [0, width] x [0, height], each cut by a diagonal in
// alternating directions; the boundary edges are segments with marker 1.
inline TriMesh structuredRectangle(int nx, int ny, double width = 1.0, double height = 1.0) {
  TriMesh mesh;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) mesh.addPoint(Vec2(width * i / nx, height * j / ny));
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0) {
        mesh.addTriangle(a, b, c);
        mesh.addTriangle(a, c, d);
      } else {
        mesh.addTriangle(a, b, d);
        mesh.addTriangle(b, c, d);
      }
    }
  addBoundarySegments(mesh);
  return mesh;
}

// ny rows of 2 nx equilateral triangles with side h, every other row of points shifted by h/2:
// a Delaunay mesh of a strip with zigzag sides. The boundary edges are segments with marker 1.
inline TriMesh equilateralStrip(int nx, int ny, double h = 1.0) {
  TriMesh mesh;
  const double rowHeight = h * std::sqrt(3.0) / 2.0;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      mesh.addPoint(Vec2(h * i + (j % 2 ? 0.5 * h : 0.0), rowHeight * j));
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (j % 2 == 0) {
        mesh.addTriangle(id(i, j), id(i + 1, j), id(i, j + 1));
        mesh.addTriangle(id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
      } else {
        mesh.addTriangle(id(i, j), id(i + 1, j + 1), id(i, j + 1));
        mesh.addTriangle(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      }
    }
  addBoundarySegments(mesh);
  return mesh;
}

// The triangles whose centroid satisfies `keep`, with the points they use (renumbered in order).
template <class Keep>
inline TriMesh keepTriangles(const TriMesh& mesh, Keep&& keep) {
  TriMesh out;
  std::vector<int> newId(static_cast<size_t>(mesh.numPoints()), -1);
  for (const Triangle& t : mesh.triangles) {
    const Vec2 centroid = (mesh.point(t[0]) + mesh.point(t[1]) + mesh.point(t[2])) / 3.0;
    if (!keep(centroid)) continue;
    Triangle kept;
    for (int k = 0; k < 3; ++k) {
      int& id = newId[static_cast<size_t>(t[k])];
      if (id < 0) id = out.addPoint(mesh.point(t[k]));
      kept[k] = id;
    }
    out.addTriangle(kept[0], kept[1], kept[2]);
  }
  addBoundarySegments(out);
  return out;
}

// The unit square, n by n, without the cells inside a centred square of half-width r: a mesh
// with one hole whose boundary edges are segments.
inline TriMesh squareWithHole(int n, double r = 0.25) {
  return keepTriangles(structuredRectangle(n, n), [r](const Vec2& c) {
    return std::abs(c.x() - 0.5) > r || std::abs(c.y() - 0.5) > r;
  });
}

// Adds the grid line y = height/2 of a structuredRectangle as interior constraint segments
// (marker 2). ny must be even.
inline void constrainMiddleRow(TriMesh& mesh, int nx, int ny) {
  const int j = ny / 2;
  for (int i = 0; i < nx; ++i) mesh.segments.push_back({j * (nx + 1) + i, j * (nx + 1) + i + 1, 2});
  mesh.buildAdjacency();
}

// Vertices that lie on no segment and on no edge with one triangle.
inline std::vector<bool> interiorVertices(const TriMesh& mesh) {
  std::vector<bool> interior(static_cast<size_t>(mesh.numPoints()), false);
  for (const Triangle& t : mesh.triangles)
    for (int v : t) interior[static_cast<size_t>(v)] = true;
  for (const Segment& s : mesh.segments)
    interior[static_cast<size_t>(s.a)] = interior[static_cast<size_t>(s.b)] = false;
  for (int t = 0; t < mesh.numTriangles(); ++t)
    for (int i = 0; i < 3; ++i)
      if (mesh.neighbours[static_cast<size_t>(t)][static_cast<size_t>(i)] < 0) {
        const Triangle& tri = mesh.triangle(t);
        interior[static_cast<size_t>(tri[(i + 1) % 3])] = false;
        interior[static_cast<size_t>(tri[(i + 2) % 3])] = false;
      }
  return interior;
}

// Moves each interior vertex by a random offset of up to `amount` times its shortest incident
// edge in each coordinate; an offset that would invert one of its triangles is tried again
// smaller. Deterministic for a seed.
inline void jitterInterior(TriMesh& mesh, double amount, std::uint32_t seed) {
  if (!mesh.hasAdjacency()) mesh.buildAdjacency();
  const std::vector<bool> interior = interiorVertices(mesh);
  std::vector<std::vector<int>> star(static_cast<size_t>(mesh.numPoints()));
  for (int t = 0; t < mesh.numTriangles(); ++t)
    for (int v : mesh.triangle(t)) star[static_cast<size_t>(v)].push_back(t);
  std::mt19937 random(seed);
  auto uniform = [&random] {  // in [-1, 1], the same on every platform
    return 2.0 * static_cast<double>(random()) / static_cast<double>(std::mt19937::max()) - 1.0;
  };
  for (int v = 0; v < mesh.numPoints(); ++v) {
    if (!interior[static_cast<size_t>(v)]) continue;
    double shortest = INFINITY;
    for (int t : star[static_cast<size_t>(v)])
      for (int w : mesh.triangle(t))
        if (w != v) shortest = std::min(shortest, (mesh.point(w) - mesh.point(v)).norm());
    const Vec2 offset(uniform(), uniform());
    const Vec2 home = mesh.point(v);
    for (double scale = amount * shortest; scale > 1e-6 * shortest; scale *= 0.5) {
      mesh.points[static_cast<size_t>(v)] = home + scale * offset;
      bool valid = true;
      for (int t : star[static_cast<size_t>(v)]) {
        const Triangle& tri = mesh.triangle(t);
        valid = valid && orient2d(mesh.point(tri[0]), mesh.point(tri[1]), mesh.point(tri[2])) > 0;
      }
      if (valid) break;
      mesh.points[static_cast<size_t>(v)] = home;
    }
  }
}

// Moves vertex v to `to` unless that would leave one of its triangles not strictly
// counter-clockwise; returns whether it moved.
inline bool moveIfValid(TriMesh& mesh, int v, const Vec2& to) {
  const Vec2 from = mesh.point(v);
  mesh.points[static_cast<size_t>(v)] = to;
  for (const Triangle& t : mesh.triangles)
    if ((t[0] == v || t[1] == v || t[2] == v) &&
        orient2d(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2])) <= 0) {
      mesh.points[static_cast<size_t>(v)] = from;
      return false;
    }
  return true;
}

// Splits triangle t at its centroid: a new valence-3 vertex.
inline void splitAtCentroid(TriMesh& mesh, int t) {
  const Triangle tri = mesh.triangle(t);
  const int v = mesh.addPoint((mesh.point(tri[0]) + mesh.point(tri[1]) + mesh.point(tri[2])) / 3.0);
  mesh.triangles[static_cast<size_t>(t)] = {tri[0], tri[1], v};
  mesh.addTriangle(tri[1], tri[2], v);
  mesh.addTriangle(tri[2], tri[0], v);
  mesh.buildAdjacency();
}

// A jittered 14 x 14 rectangle with a square hole, an interior constraint along y = 0.5,
// vertices crowded onto their neighbours (tiny edges) and valence-3 vertices: work for every
// stage of the cleanup. Deterministic for a seed.
inline TriMesh crowdedMesh(std::uint32_t seed) {
  TriMesh mesh = keepTriangles(structuredRectangle(14, 14), [](const Vec2& c) {
    return std::abs(c.x() - 0.7) > 0.1 || std::abs(c.y() - 0.3) > 0.1;
  });
  for (int j = 0; j < 14; ++j) {
    const Vec2 a(j / 14.0, 0.5), b((j + 1) / 14.0, 0.5);
    int ia = -1, ib = -1;
    for (int v = 0; v < mesh.numPoints(); ++v) {
      if (mesh.point(v) == a) ia = v;
      if (mesh.point(v) == b) ib = v;
    }
    mesh.segments.push_back({ia, ib, 2});
  }
  mesh.buildAdjacency();
  jitterInterior(mesh, 0.45, seed);
  for (int t = 5; t < mesh.numTriangles(); t += 37) splitAtCentroid(mesh, t);
  const std::vector<bool> interior = interiorVertices(mesh);
  for (int v = 0; v + 1 < mesh.numPoints(); v += 11)
    if (interior[static_cast<size_t>(v)])
      moveIfValid(mesh, v, 0.15 * mesh.point(v) + 0.85 * mesh.point(v + 1));
  return mesh;
}

// One interior vertex whose neighbours' centroid lies outside its star polygon: plain Laplacian
// smoothing inverts two of its triangles. Vertex 0 is the interior one; the ring is boundary.
inline TriMesh invertingStar() {
  TriMesh mesh;
  mesh.addPoint(Vec2(0, 0));
  for (Vec2 p : {Vec2(3, 0), Vec2(0, 1), Vec2(-3, 0), Vec2(-1, -3), Vec2(0, -0.1), Vec2(1, -3)})
    mesh.addPoint(p);
  for (int i = 1; i <= 6; ++i) mesh.addTriangle(0, i, i % 6 + 1);
  addBoundarySegments(mesh);
  return mesh;
}

// A topology check for improvement results, independent of the code under test: every triangle
// strictly counter-clockwise (exact), the neighbour table and the constrained flags equal to a
// fresh rebuild, every segment a mesh edge, and every point on some triangle. Returns an empty
// string when all hold, else the first problem.
inline std::string meshProblem(const TriMesh& mesh) {
  if (!mesh.hasAdjacency()) return "no adjacency";
  if (mesh.tags.size() != mesh.triangles.size()) return "tags and triangles differ in number";
  std::vector<bool> used(static_cast<size_t>(mesh.numPoints()), false);
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Triangle& tri = mesh.triangle(t);
    for (int v : tri) {
      if (v < 0 || v >= mesh.numPoints()) return "triangle " + std::to_string(t) + " bad vertex";
      used[static_cast<size_t>(v)] = true;
    }
    if (orient2d(mesh.point(tri[0]), mesh.point(tri[1]), mesh.point(tri[2])) <= 0)
      return "triangle " + std::to_string(t) + " is not counter-clockwise";
  }
  for (size_t v = 0; v < used.size(); ++v)
    if (!used[v]) return "point " + std::to_string(v) + " is on no triangle";
  TriMesh rebuilt = mesh;
  rebuilt.buildAdjacency();
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    if (rebuilt.neighbours[static_cast<size_t>(t)] != mesh.neighbours[static_cast<size_t>(t)])
      return "neighbours of triangle " + std::to_string(t) + " are stale";
    if (rebuilt.constrainedEdges[static_cast<size_t>(t)] !=
        mesh.constrainedEdges[static_cast<size_t>(t)])
      return "constrained flags of triangle " + std::to_string(t) + " are stale";
  }
  // Every segment must be an edge: count the constrained edges (interior ones twice).
  size_t flagged = 0, boundaryFlagged = 0;
  for (int t = 0; t < mesh.numTriangles(); ++t)
    for (int i = 0; i < 3; ++i)
      if (mesh.isConstrained(t, i)) {
        ++flagged;
        if (mesh.neighbours[static_cast<size_t>(t)][static_cast<size_t>(i)] < 0) ++boundaryFlagged;
      }
  const size_t edges = boundaryFlagged + (flagged - boundaryFlagged) / 2;
  if (edges != mesh.segments.size())
    return std::to_string(mesh.segments.size()) + " segments but " + std::to_string(edges) +
           " constrained edges";
  return {};
}

// The domain a test mesh covers: its segments, with a hole point in each clockwise loop.
inline Domain domainOf(const TriMesh& mesh) {
  return boundaryDomain(mesh);
}

// Everything an improved mesh must satisfy: verifyTopology against the domain, plus the
// incrementally kept tables equal to a rebuild (meshProblem). Empty when all hold.
inline std::string improvedMeshProblem(const TriMesh& mesh, const Domain& domain) {
  const TopologyReport report = verifyTopology(mesh, domain);
  if (!report.ok()) return report.summary();
  return meshProblem(mesh);
}

}  // namespace fm::test
