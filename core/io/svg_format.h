#pragma once

#include <string>
#include <vector>

#include "core/domain/domain.h"

namespace fm {

struct SvgImportOptions {
  // The largest distance between a curve and its flattened polyline, in the drawing's units
  // after transforms. 0: a thousandth of the drawing's larger extent.
  double tolerance = 0.0;
};

// A loop of the domain read, named from its element's id.
struct SvgLoop {
  std::string name;  // the element's id, else "<path> at line N"
  int line = 0;      // the line of the element's start tag
  int firstVertex = 0;
  int vertexCount = 0;
  bool hole = false;
};

struct SvgContents {
  Domain domain;
  std::vector<SvgLoop> loops;
  double tolerance = 0.0;  // the flattening tolerance used
};

// Reads the outlines of an SVG drawing as a domain: every subpath of a <path>, and every
// <polygon>, <polyline>, <rect>, <circle> and <ellipse>, is a closed loop (as SVG fills them),
// with the transforms of the element and its groups applied, arcs and Bézier curves flattened to
// the tolerance, and y flipped so that the drawing is upright in the y-up plane. Loops inside an
// odd number of others are holes (marker 2, with a hole point), the rest outer loops (marker 1).
// Nothing is repaired: overlapping shapes stay, for validate() and repair. Elements inside
// <defs>, <clipPath>, <mask>, <marker>, <pattern> and <symbol> are not drawn and are skipped, as
// are <line>, <text>, <use> and <image>. Throws FormatError naming the line of anything
// malformed, or when the file holds no outline.
SvgContents readSvg(const std::string& path, const SvgImportOptions& options = {});

}  // namespace fm
