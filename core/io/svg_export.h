#pragma once

#include <optional>
#include <string>

#include "core/domain/domain.h"
#include "core/mesh/tri_mesh.h"
#include "core/quality/quality_stats.h"

// A figure of a domain and/or a mesh as SVG: y points up as in the model, the drawing fits a
// viewBox of `width` pixels along its longer side plus a margin.
namespace fm {

struct SvgOptions {
  double width = 800.0;  // pixels along the longer side of the model's box
  double margin = 20.0;
  bool drawDomain = true;  // segments, vertices, hole points (x) and region points (+)
  bool drawMesh = true;
  // Fill each triangle by this metric, red (poor) to green (good), with a colour bar.
  std::optional<Metric> colourBy;
  TargetSizeAt targetAt = {};  // for colouring by size ratio
};

// Red-to-green colour position in [0, 1] (1 = best) of a metric value: the natural range for
// bounded metrics; aspect 2/sqrt(3)..4 and size ratio by |log2| up to 1 for the others.
double qualityColourPosition(Metric metric, double value);

std::string svgDocument(const Domain* domain, const TriMesh* mesh, const SvgOptions& options = {});
// Throws FormatError when there is nothing to draw or the file cannot be written.
void writeSvg(const std::string& path, const Domain* domain, const TriMesh* mesh,
              const SvgOptions& options = {});

}  // namespace fm
