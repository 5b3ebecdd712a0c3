#include "core/hybrid/mesh_size_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fm {

MeshSizeField::MeshSizeField(const TriMesh& mesh, const std::vector<double>& sizes)
    : points_(mesh.points), triangles_(mesh.triangles), sizes_(sizes) {
  if (sizes_.size() != points_.size() || triangles_.empty())
    throw std::invalid_argument("a mesh size field needs triangles and one size per vertex");
  min_ = std::numeric_limits<double>::infinity();
  max_ = 0.0;
  for (const Triangle& t : triangles_)
    for (int v : t) {
      box_.extend(points_[static_cast<size_t>(v)]);
      min_ = std::min(min_, sizes_[static_cast<size_t>(v)]);
      max_ = std::max(max_, sizes_[static_cast<size_t>(v)]);
    }
  const Vec2 extent = box_.size();
  const double area = std::max(extent.x() * extent.y(), 1e-300);
  cell_ = std::sqrt(2.0 * area / static_cast<double>(triangles_.size()));
  if (!(cell_ > 0)) cell_ = std::max({extent.x(), extent.y(), 1.0});
  nx_ = std::clamp(static_cast<int>(extent.x() / cell_) + 1, 1, 4096);
  ny_ = std::clamp(static_cast<int>(extent.y() / cell_) + 1, 1, 4096);
  cell_ = std::max(extent.x() / nx_, extent.y() / ny_) * (1.0 + 1e-12);
  if (!(cell_ > 0)) cell_ = 1.0;

  const size_t cells = static_cast<size_t>(nx_) * static_cast<size_t>(ny_);
  offsets_.assign(cells + 1, 0);
  cellMin_.assign(cells, std::numeric_limits<double>::infinity());
  auto range = [&](const Triangle& t, int& x0, int& x1, int& y0, int& y1) {
    BBox b;
    for (int v : t) b.extend(points_[static_cast<size_t>(v)]);
    x0 = cellX(b.min.x()), x1 = cellX(b.max.x()), y0 = cellY(b.min.y()), y1 = cellY(b.max.y());
  };
  for (const Triangle& t : triangles_) {
    int x0, x1, y0, y1;
    range(t, x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) ++offsets_[static_cast<size_t>(y * nx_ + x) + 1];
  }
  for (size_t c = 0; c < cells; ++c) offsets_[c + 1] += offsets_[c];
  entries_.resize(static_cast<size_t>(offsets_[cells]));
  std::vector<int> fill(offsets_.begin(), offsets_.end() - 1);
  for (int i = 0; i < static_cast<int>(triangles_.size()); ++i) {
    const Triangle& t = triangles_[static_cast<size_t>(i)];
    int x0, x1, y0, y1;
    range(t, x0, x1, y0, y1);
    const double low =
        std::min({sizes_[static_cast<size_t>(t[0])], sizes_[static_cast<size_t>(t[1])],
                  sizes_[static_cast<size_t>(t[2])]});
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const size_t c = static_cast<size_t>(y * nx_ + x);
        entries_[static_cast<size_t>(fill[c]++)] = i;
        cellMin_[c] = std::min(cellMin_[c], low);
      }
  }
  // A point in an empty cell takes a value from farther away: only the global bound holds there.
  for (double& m : cellMin_)
    if (!std::isfinite(m)) m = min_;
}

int MeshSizeField::cellX(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - box_.min.x()) / cell_)), 0, nx_ - 1);
}

int MeshSizeField::cellY(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - box_.min.y()) / cell_)), 0, ny_ - 1);
}

double MeshSizeField::valueAt(int t, const Vec2& p, double& distance2) const {
  const Triangle& c = triangles_[static_cast<size_t>(t)];
  const Vec2& a = points_[static_cast<size_t>(c[0])];
  const Vec2& b = points_[static_cast<size_t>(c[1])];
  const Vec2& d = points_[static_cast<size_t>(c[2])];
  const double sa = sizes_[static_cast<size_t>(c[0])], sb = sizes_[static_cast<size_t>(c[1])],
               sd = sizes_[static_cast<size_t>(c[2])];
  auto cross = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double area = cross(b - a, d - a);
  if (area > 0) {
    const double l0 = cross(d - b, p - b) / area;  // weight of a
    const double l1 = cross(a - d, p - d) / area;  // of b
    const double l2 = 1.0 - l0 - l1;               // of d
    if (l0 >= 0 && l1 >= 0 && l2 >= 0) {
      distance2 = 0.0;
      return l0 * sa + l1 * sb + l2 * sd;
    }
  }
  // Outside: the nearest point of the three edges.
  double best = std::numeric_limits<double>::infinity(), value = sa;
  auto edge = [&](const Vec2& u, const Vec2& v, double su, double sv) {
    const Vec2 e = v - u;
    const double l2 = e.squaredNorm();
    const double s = l2 > 0 ? std::clamp((p - u).dot(e) / l2, 0.0, 1.0) : 0.0;
    const double d2 = (u + s * e - p).squaredNorm();
    if (d2 < best) {
      best = d2;
      value = su + s * (sv - su);
    }
  };
  edge(a, b, sa, sb);
  edge(b, d, sb, sd);
  edge(d, a, sd, sa);
  distance2 = best;
  return value;
}

double MeshSizeField::size(const Vec2& p) const {
  const int cx = cellX(p.x()), cy = cellY(p.y());
  double best = std::numeric_limits<double>::infinity(), value = min_;
  for (int ring = 0; ring <= std::max(nx_, ny_); ++ring) {
    for (int y = std::max(cy - ring, 0); y <= std::min(cy + ring, ny_ - 1); ++y)
      for (int x = std::max(cx - ring, 0); x <= std::min(cx + ring, nx_ - 1); ++x) {
        if (std::max(std::abs(x - cx), std::abs(y - cy)) != ring) continue;
        const size_t c = static_cast<size_t>(y * nx_ + x);
        for (int k = offsets_[c]; k < offsets_[c + 1]; ++k) {
          double d2 = 0.0;
          const double v = valueAt(entries_[static_cast<size_t>(k)], p, d2);
          if (d2 == 0.0) return v;
          if (d2 < best) best = d2, value = v;
        }
      }
    if (std::isfinite(best)) return value;
  }
  return value;
}

double MeshSizeField::minSize(const BBox& box) const {
  if (box.empty()) return min_;
  double low = std::numeric_limits<double>::infinity();
  for (int y = cellY(box.min.y()); y <= cellY(box.max.y()); ++y)
    for (int x = cellX(box.min.x()); x <= cellX(box.max.x()); ++x)
      low = std::min(low, cellMin_[static_cast<size_t>(y * nx_ + x)]);
  return low;
}

}  // namespace fm
