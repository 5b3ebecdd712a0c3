// Delaunay benchmarks, one JSON line each:
//   bench_delaunay --points N [--repeat R]
//       the Delaunay triangulation of N random points in the unit square (BRIO order, walks);
//   bench_delaunay --triangles N [--min-angle D] [--repeat R] [--geo FILE] [--poly FILE]
//       ruppert --min-angle D (default 30) on the unit square minus a circle of radius 0.25, its
//       boundary pre-discretised for about N triangles and the area bound set to match; --geo
//       writes the same boundary for gmsh (-2 -algo del2d), --poly for the CLI.
// Medians of R runs (default 3), wall and thread CPU seconds.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/geo_writer.h"
#include "bench/size_arguments.h"
#include "core/delaunay/delaunay_mesher.h"
#include "core/delaunay/delaunay_triangulation.h"
#include "core/delaunay/insertion_order.h"
#include "core/domain/domain_topology.h"
#include "core/io/file_io.h"
#include "core/mesh/verify_topology.h"
#include "core/quality/quality_stats.h"
#include "support/random_domains.h"
#include "support/test_domains.h"

using namespace fm;

namespace {

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

int benchPoints(int n, int repeat) {
  testing::SplitMix64 rng(1);
  std::vector<Vec2> points(static_cast<size_t>(n));
  for (Vec2& p : points) p = Vec2(rng.uniform(), rng.uniform());
  std::vector<double> walls, cpus, orders;
  int triangles = 0;
  for (int r = 0; r < repeat; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const double cpuStart = threadCpuSeconds();
    const std::vector<int> order = brioOrder(points);
    orders.push_back(seconds(start));
    BBox box;
    box.extend(Vec2(0, 0));
    box.extend(Vec2(1, 1));
    DelaunayTriangulation dt(box);
    for (int i : order) dt.insert(points[static_cast<size_t>(i)]);
    walls.push_back(seconds(start));
    cpus.push_back(threadCpuSeconds() - cpuStart);
    triangles = 0;
    for (int t = 0; t < dt.numSlots(); ++t)
      if (dt.alive(t) && !dt.touchesSuper(t)) ++triangles;
  }
  const nlohmann::ordered_json out = {
      {"bench", "delaunay_points"},      {"points", n},
      {"triangles", triangles},          {"repeat", repeat},
      {"order_seconds", median(orders)}, {"seconds", median(walls)},
      {"cpu_seconds", median(cpus)},     {"triangles_per_second", triangles / median(walls)}};
  std::cout << out.dump() << "\n";
  return 0;
}

int benchRuppert(double triangles, double minAngle, int repeat, const std::string& geo,
                 const std::string& poly) {
  // Boundary pieces the side of an equilateral triangle of the mean area; Ruppert's triangles
  // under an area bound average about 0.65 of it (measured), hence the bound's factor.
  const double h = std::sqrt(bench::kArea / (0.4330127018922193 * triangles));
  const auto domain = std::make_shared<const Domain>(test::squareMinusCircle(h, bench::kRadius));
  if (!geo.empty()) bench::writeGeo(geo, *domain, h);
  if (!poly.empty()) writeFile(poly, Project{*domain, std::nullopt, MeshOptions{}});
  const auto topology = std::make_shared<const DomainTopology>(analyseTopology(*domain));
  DelaunayOptions options;
  options.minAngle = minAngle;
  options.maxArea = 1.55 * bench::kArea / triangles;
  std::vector<double> walls, cpus;
  TriMesh mesh;
  DelaunayReport report;
  for (int r = 0; r < repeat; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const double cpuStart = threadCpuSeconds();
    DelaunayMesher mesher(domain, topology, DelaunayMesher::Mode::Refine, options);
    const RunOutcome outcome = runToEnd(mesher);
    if (!outcome.ok()) {
      std::cerr << "bench_delaunay: " << outcome.error->message << "\n";
      return 1;
    }
    walls.push_back(seconds(start));
    cpus.push_back(threadCpuSeconds() - cpuStart);
    if (r + 1 == repeat) {
      mesh = mesher.mesh();
      report = mesher.report();
    }
  }
  const TopologyReport topo = verifyTopology(mesh, *domain);
  const QualitySummary rho = summarizeQuality(qualityValues(mesh, Metric::RadiusRatio), 0.8);
  const QualitySummary angle = summarizeQuality(qualityValues(mesh, Metric::MinAngle), 30.0);
  const nlohmann::ordered_json out = {{"bench", "ruppert"},
                                      {"min_angle_bound", minAngle},
                                      {"max_area", options.maxArea},
                                      {"boundary_h", h},
                                      {"boundary_vertices", domain->vertices.size()},
                                      {"triangles", mesh.numTriangles()},
                                      {"steiner_points", report.steinerPoints},
                                      {"repeat", repeat},
                                      {"seconds", median(walls)},
                                      {"cpu_seconds", median(cpus)},
                                      {"triangles_per_second", mesh.numTriangles() / median(walls)},
                                      {"valid", topo.ok()},
                                      {"rho_mean", rho.mean},
                                      {"rho_below_0_8", rho.belowThreshold},
                                      {"min_angle", angle.min},
                                      {"angle_below_30", angle.belowThreshold}};
  std::cout << out.dump() << "\n";
  return topo.ok() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  int points = 0, repeat = 3;
  double triangles = 0, minAngle = 30;
  std::string geo, poly;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "bench_delaunay: " << arg << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--points") {
      points = std::stoi(next());
    } else if (arg == "--triangles") {
      triangles = std::stod(next());
    } else if (arg == "--min-angle") {
      minAngle = std::stod(next());
    } else if (arg == "--repeat") {
      repeat = std::max(1, std::stoi(next()));
    } else if (arg == "--geo") {
      geo = next();
    } else if (arg == "--poly") {
      poly = next();
    } else {
      std::cerr << "usage: bench_delaunay --points N | --triangles N [--min-angle D] [--repeat R] "
                   "[--geo FILE] [--poly FILE]\n";
      return 2;
    }
  }
  if (points > 0) return benchPoints(points, repeat);
  if (triangles > 0) return benchRuppert(triangles, minAngle, repeat, geo, poly);
  std::cerr << "bench_delaunay: give --points N or --triangles N\n";
  return 2;
}
