#pragma once

// The front index on Boost.Geometry's R-tree (quadratic split, 16 entries per node): the
// alternative the bucket grid is measured against in bench_af --index rtree.
// Debian 12's Boost 1.74 geometry still includes headers it has deprecated.
#define BOOST_ALLOW_DEPRECATED_HEADERS
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <vector>

#include "core/front/front_index.h"

namespace fm::bench {

class RtreeFrontIndex final : public FrontIndex {
 public:
  void insert(int item, const BBox& box) override { tree_.insert({toBox(box), item}); }
  void remove(int item, const BBox& box) override { tree_.remove(Value{toBox(box), item}); }
  void query(const BBox& box, std::vector<int>& out) override {
    found_.clear();
    tree_.query(boost::geometry::index::intersects(toBox(box)), std::back_inserter(found_));
    for (const Value& v : found_) out.push_back(v.second);
  }

 private:
  using Point = boost::geometry::model::point<double, 2, boost::geometry::cs::cartesian>;
  using Box = boost::geometry::model::box<Point>;
  using Value = std::pair<Box, int>;
  static Box toBox(const BBox& b) {
    return Box(Point(b.min.x(), b.min.y()), Point(b.max.x(), b.max.y()));
  }
  boost::geometry::index::rtree<Value, boost::geometry::index::quadratic<16>> tree_;
  std::vector<Value> found_;
};

}  // namespace fm::bench
