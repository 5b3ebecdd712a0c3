#pragma once

#include <string>
#include <vector>

#include "core/domain/domain.h"
#include "core/mesh/tri_mesh.h"

// Shewchuk's Triangle formats: .node (points), .poly (a planar straight-line graph), .ele
// (triangles). Read as Triangle reads them:
// - items are numbered from 0 or 1, whichever the first point of the node list uses, and every
//   index in the file uses the same base; points must be numbered consecutively;
// - '#' starts a comment anywhere; blank lines are skipped; header fields after the first may
//   be left out (dimension 2, no attributes, no markers, 3 nodes per triangle);
// - a .poly whose vertex section is empty (count 0) takes its vertices from the .node file with
//   the same base name;
// - the holes section is required, the regions section optional; a region line may leave out
//   its maximum area; a non-positive area means no constraint.
// FrontMesh's own meanings: the first point attribute of a .node or .poly is the vertex's target
// size (0: not set); further point attributes are read and dropped. The first triangle attribute
// of an .ele file is the triangle's tag, and must be an integer.
// Anything else that does not fit (a wrong field count, an index out of range, a non-finite
// number, a missing section, text after the last section) is a FormatError naming the line.
namespace fm {

struct NodeList {
  std::vector<DomainVertex> vertices;
  int firstIndex = 0;  // 0 or 1: the first point's number, the base of every index in the files
};

NodeList readNode(const std::string& path);
Domain readPoly(const std::string& path);

// A mesh from X.ele and X.node (path may name either). When X.poly exists and its vertex section
// is empty (as Triangle -p writes it next to its output), its segments become the mesh's
// segments (plus any boundary edge it lacks) and its holes and regions are returned too.
// Otherwise the segments are the mesh's boundary edges.
struct TriangleMesh {
  TriMesh mesh;
  std::vector<Vec2> holes;
  std::vector<Region> regions;
};
TriangleMesh readTriangleMesh(const std::string& path);

// A domain is written numbered from its idBase (0, or 1 for anything else), so ids in messages
// keep matching the file; a mesh is written 1-based, as Triangle does by default. Point markers
// are always written, a target-size attribute when any vertex has a size.
void writePoly(const std::string& path, const Domain& domain);
void writeNode(const std::string& path, const Domain& domain);
// Writes X.node and X.ele (path may name either) and, when the mesh has segments, X.poly with an
// empty vertex section, the segments, holes and regions. Refuses to replace an X.poly that
// holds its own vertices (a domain file, likely the mesh's input). threads: formatting (0: all);
// the files are the same for any count.
void writeTriangleMesh(const std::string& path, const TriMesh& mesh,
                       const std::vector<Vec2>& holes = {}, const std::vector<Region>& regions = {},
                       int threads = 1);

}  // namespace fm
