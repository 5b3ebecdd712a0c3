#include "core/io/svg_export.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "core/io/format_error.h"
#include "core/io/text_io.h"

namespace fm {

namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}

std::string hexColour(const std::array<double, 3>& rgb) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x",
                static_cast<unsigned>(std::lround(std::clamp(rgb[0], 0.0, 1.0) * 255)),
                static_cast<unsigned>(std::lround(std::clamp(rgb[1], 0.0, 1.0) * 255)),
                static_cast<unsigned>(std::lround(std::clamp(rgb[2], 0.0, 1.0) * 255)));
  return buffer;
}

// Red (poor) through yellow to green (good); grey for an undefined value.
std::string rampColour(double position) {
  if (std::isnan(position)) return "#bbbbbb";
  const std::array<double, 3> red{0.84, 0.19, 0.15}, yellow{1.0, 0.85, 0.25},
      green{0.10, 0.60, 0.31};
  const double p = std::clamp(position, 0.0, 1.0);
  const auto& from = p < 0.5 ? red : yellow;
  const auto& to = p < 0.5 ? yellow : green;
  const double f = p < 0.5 ? p * 2 : (p - 0.5) * 2;
  return hexColour({from[0] + f * (to[0] - from[0]), from[1] + f * (to[1] - from[1]),
                    from[2] + f * (to[2] - from[2])});
}

// Model to picture coordinates, with y flipped so that up stays up.
struct Frame {
  BBox box;
  double scale = 1.0;
  double margin = 0.0;
  double x(double mx) const { return margin + (mx - box.min.x()) * scale; }
  double y(double my) const { return margin + (box.max.y() - my) * scale; }
  std::string point(const Vec2& p) const {
    std::string text = number(x(p.x()));
    text += ',';
    text += number(y(p.y()));
    return text;
  }
};

template <class... Parts>
void append(std::string& out, const Parts&... parts) {
  (out.append(std::string_view(parts)), ...);
}

}  // namespace

double qualityColourPosition(Metric metric, double value) {
  if (std::isnan(value)) return value;
  switch (metric) {
    case Metric::RadiusRatio:
      return std::clamp(value, 0.0, 1.0);
    case Metric::MinAngle:
      return std::clamp(value / 60.0, 0.0, 1.0);
    case Metric::MaxAngle:
      return std::clamp((180.0 - value) / 120.0, 0.0, 1.0);
    case Metric::AspectRatio: {
      const double best = 2.0 / std::sqrt(3.0), poor = 4.0;
      return std::clamp((poor - value) / (poor - best), 0.0, 1.0);
    }
    case Metric::SizeRatio:
      return value > 0 ? 1.0 - std::clamp(std::abs(std::log2(value)), 0.0, 1.0) : 0.0;
  }
  return 0.0;
}

std::string svgDocument(const Domain* domain, const TriMesh* mesh, const SvgOptions& options) {
  const Domain* shownDomain = options.drawDomain && domain && !domain->empty() ? domain : nullptr;
  const TriMesh* shownMesh = options.drawMesh && mesh && mesh->numPoints() > 0 ? mesh : nullptr;
  Frame frame;
  if (shownDomain) {
    frame.box.extend(shownDomain->bounds());
    for (const Vec2& h : shownDomain->holes) frame.box.extend(h);
    for (const Region& r : shownDomain->regions) frame.box.extend(r.point);
  }
  if (shownMesh) frame.box.extend(shownMesh->bounds());
  const Vec2 size = frame.box.size();
  const double longer = std::max(size.x(), size.y());
  frame.scale = options.width / (longer > 0 ? longer : 1.0);
  frame.margin = options.margin;
  const bool legend = shownMesh && options.colourBy && shownMesh->numTriangles() > 0;
  const double width = size.x() * frame.scale + 2 * options.margin;
  const double height = size.y() * frame.scale + 2 * options.margin + (legend ? 40.0 : 0.0);

  std::string svg;
  append(svg, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  append(svg, "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"", number(width),
         "\" height=\"", number(height), "\" viewBox=\"0 0 ", number(width), " ", number(height),
         "\">\n");
  append(svg, "<title>FrontMesh</title>\n");
  append(svg, "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n");

  if (shownMesh && shownMesh->numTriangles() > 0) {
    // Thin edges for fine meshes, so the fill still shows.
    double edgeSum = 0;
    for (const Triangle& t : shownMesh->triangles)
      edgeSum += (shownMesh->point(t[1]) - shownMesh->point(t[0])).norm();
    const double meanEdge = edgeSum / shownMesh->numTriangles() * frame.scale;
    const double stroke = std::clamp(0.08 * meanEdge, 0.05, 0.6);
    append(svg, "<g id=\"mesh\" stroke=\"#4d4d4d\" stroke-width=\"", number(stroke),
           "\" stroke-linejoin=\"round\">\n");
    if (options.colourBy) {
      const std::vector<double> values =
          qualityValues(*shownMesh, *options.colourBy, options.targetAt);
      for (size_t t = 0; t < shownMesh->triangles.size(); ++t) {
        const Triangle& tri = shownMesh->triangles[t];
        append(svg, "<polygon points=\"", frame.point(shownMesh->point(tri[0])), " ",
               frame.point(shownMesh->point(tri[1])), " ", frame.point(shownMesh->point(tri[2])),
               "\" fill=\"", rampColour(qualityColourPosition(*options.colourBy, values[t])),
               "\"/>\n");
      }
    } else {
      append(svg, "<path fill=\"#e6edf7\" d=\"");
      for (const Triangle& tri : shownMesh->triangles)
        append(svg, "M", frame.point(shownMesh->point(tri[0])), "L",
               frame.point(shownMesh->point(tri[1])), "L", frame.point(shownMesh->point(tri[2])),
               "Z");
      append(svg, "\"/>\n");
    }
    append(svg, "</g>\n");
  }
  if (shownMesh && !shownMesh->segments.empty()) {
    append(svg,
           "<path id=\"mesh-segments\" fill=\"none\" stroke=\"black\" stroke-width=\"1.2\" d=\"");
    for (const Segment& s : shownMesh->segments)
      append(svg, "M", frame.point(shownMesh->point(s.a)), "L", frame.point(shownMesh->point(s.b)));
    append(svg, "\"/>\n");
  }
  if (shownDomain) {
    const int n = static_cast<int>(shownDomain->vertices.size());
    append(svg, "<g id=\"domain\">\n");
    append(
        svg,
        "<path fill=\"none\" stroke=\"#1f4e9c\" stroke-width=\"2\" stroke-linecap=\"round\" d=\"");
    for (const Segment& s : shownDomain->segments)
      if (s.a >= 0 && s.a < n && s.b >= 0 && s.b < n)
        append(svg, "M", frame.point(shownDomain->point(s.a)), "L",
               frame.point(shownDomain->point(s.b)));
    append(svg, "\"/>\n<g fill=\"#1f4e9c\">\n");
    for (const DomainVertex& v : shownDomain->vertices)
      append(svg, "<circle cx=\"", number(frame.x(v.position.x())), "\" cy=\"",
             number(frame.y(v.position.y())), "\" r=\"2.5\"/>\n");
    append(svg, "</g>\n");
    const double arm = 5;
    for (const Vec2& h : shownDomain->holes) {
      const double x = frame.x(h.x()), y = frame.y(h.y());
      append(svg, "<path class=\"hole\" stroke=\"#c0392b\" stroke-width=\"2\" d=\"M",
             number(x - arm), ",", number(y - arm), "L", number(x + arm), ",", number(y + arm), "M",
             number(x - arm), ",", number(y + arm), "L", number(x + arm), ",", number(y - arm),
             "\"/>\n");
    }
    for (const Region& r : shownDomain->regions) {
      const double x = frame.x(r.point.x()), y = frame.y(r.point.y());
      append(svg, "<path class=\"region\" stroke=\"#27ae60\" stroke-width=\"2\" d=\"M",
             number(x - arm), ",", number(y), "L", number(x + arm), ",", number(y), "M", number(x),
             ",", number(y - arm), "L", number(x), ",", number(y + arm), "\"/>\n");
    }
    append(svg, "</g>\n");
  }
  if (legend) {
    const double top = height - 30, left = options.margin, barWidth = 200, steps = 20;
    append(svg, "<g id=\"legend\" font-family=\"sans-serif\" font-size=\"11\">\n");
    for (int i = 0; i < steps; ++i)
      append(svg, "<rect x=\"", number(left + i * barWidth / steps), "\" y=\"", number(top),
             "\" width=\"", number(barWidth / steps + 0.5), "\" height=\"10\" fill=\"",
             rampColour((i + 0.5) / steps), "\"/>\n");
    append(svg, "<text x=\"", number(left), "\" y=\"", number(top + 23), "\">poor</text>\n");
    append(svg, "<text x=\"", number(left + barWidth), "\" y=\"", number(top + 23),
           "\" text-anchor=\"end\">good</text>\n");
    append(svg, "<text x=\"", number(left + barWidth + 10), "\" y=\"", number(top + 9), "\">",
           std::string(metricName(*options.colourBy)), "</text>\n");
    append(svg, "</g>\n");
  }
  append(svg, "</svg>\n");
  return svg;
}

void writeSvg(const std::string& path, const Domain* domain, const TriMesh* mesh,
              const SvgOptions& options) {
  const bool anything = (options.drawDomain && domain && !domain->empty()) ||
                        (options.drawMesh && mesh && mesh->numPoints() > 0);
  if (!anything) throw FormatError(path, 0, "nothing to draw: no domain or mesh");
  TextWriter out;
  out << svgDocument(domain, mesh, options);
  out.save(path);
}

}  // namespace fm
