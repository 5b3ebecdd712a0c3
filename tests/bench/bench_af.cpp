// Advancing-front benchmark on the unit square minus a circle of radius 0.25, its boundary
// pre-discretised at h. One size per run (so that /usr/bin/time -v measures its peak memory);
// prints one JSON line. tests/bench/compare_gmsh.sh runs the sizes and Gmsh side by side.
//
//   bench_af --triangles N | --h H  [--size auto|uniform] [--index grid|rtree] [--repeat R]
//            [--geo FILE] [--poly FILE] [--verify]
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/domain/domain_topology.h"
#include "core/front/advancing_front.h"
#include "core/front/bucket_grid.h"
#include "core/improve/light_cleanup.h"
#include "core/io/file_io.h"
#include "core/mesh/verify_topology.h"
#include "core/quality/quality_stats.h"
#include "core/sizing/domain_size_field.h"
#ifdef FRONTMESH_HAVE_BOOST_GEOMETRY
#include "bench/rtree_front_index.h"
#endif
#include "bench/geo_writer.h"
#include "bench/size_arguments.h"
#include "support/test_domains.h"

using namespace fm;

namespace {

nlohmann::ordered_json quality(const TriMesh& mesh) {
  const QualitySummary rho = summarizeQuality(qualityValues(mesh, Metric::RadiusRatio), 0.5);
  const QualitySummary angle = summarizeQuality(qualityValues(mesh, Metric::MinAngle), 30.0);
  return {{"rho_mean", rho.mean},
          {"rho_min", rho.min},
          {"rho_p1", rho.p1},
          {"rho_below_0_5", rho.belowThreshold},
          {"min_angle", angle.min},
          {"min_angle_mean", angle.mean},
          {"angle_below_30", angle.belowThreshold}};
}

double peakRssBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) * 1024.0;
}

// CPU time of this thread: on a shared machine it says more than the wall clock.
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  bench::SizeArguments target;
  std::string index = "grid", geo, poly;
  int repeat = 1;
  bool verify = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "bench_af: " << arg << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (target.take(arg, next)) {
      continue;
    } else if (arg == "--index") {
      index = next();
    } else if (arg == "--repeat") {
      repeat = std::max(1, std::stoi(next()));
    } else if (arg == "--geo") {
      geo = next();
    } else if (arg == "--poly") {
      poly = next();
    } else if (arg == "--verify") {
      verify = true;
    } else {
      std::cerr << "usage: bench_af --triangles N | --h H [--size auto|uniform] [--index "
                   "grid|rtree] [--repeat R]"
                   " [--geo FILE] [--poly FILE] [--verify]\n";
      return 2;
    }
  }
  const double h = target.h;
  const std::string& sizing = target.sizing;
  if (!(h > 0)) {
    std::cerr << "bench_af: give --triangles N or --h H\n";
    return 2;
  }
  const Domain domain = test::squareMinusCircle(h, bench::kRadius);
  if (!geo.empty()) bench::writeGeo(geo, domain, h);
  if (!poly.empty()) writeFile(poly, Project{domain, std::nullopt, MeshOptions{}});
  const double baseline = peakRssBytes();

  const auto sizingStart = std::chrono::steady_clock::now();
  const DomainTopology topology = analyseTopology(domain);
  SizeOptions sizeOptions;
  sizeOptions.automatic = sizing != "uniform";
  sizeOptions.h = h;
  const std::shared_ptr<const SizeField> size = makeSizeField(domain, topology, sizeOptions);
  const double sizingSeconds = seconds(sizingStart);

  std::vector<double> meshTimes, meshCpuTimes;
  TriMesh mesh;
  int fallbacks = 0;
  for (int r = 0; r < repeat; ++r) {
    mesh = TriMesh{};
    const auto start = std::chrono::steady_clock::now();
    const double cpuStart = threadCpuSeconds();
    std::unique_ptr<FrontIndex> frontIndex;
    if (index == "grid") {
      frontIndex = std::make_unique<BucketGrid>(domain.bounds(), *size);
#ifdef FRONTMESH_HAVE_BOOST_GEOMETRY
    } else if (index == "rtree") {
      frontIndex = std::make_unique<bench::RtreeFrontIndex>();
#endif
    } else {
      std::cerr << "bench_af: unknown or unavailable index '" << index << "'\n";
      return 2;
    }
    std::vector<Vec2> points;
    for (const DomainVertex& v : domain.vertices) points.push_back(v.position);
    std::vector<AdvancingFront::SeedEdge> seeds;
    for (const auto& be : topology.boundaryEdges) seeds.push_back({be.edge, 0});
    std::vector<Segment> segments = domain.segments;
    AdvancingFront af(std::move(points), seeds, {}, std::move(segments), size, FrontOptions{},
                      std::move(frontIndex));
    const RunOutcome outcome = runToEnd(af);
    meshTimes.push_back(seconds(start));
    meshCpuTimes.push_back(threadCpuSeconds() - cpuStart);
    if (!outcome.ok()) {
      std::cerr << "bench_af: meshing failed: " << outcome.error->message << "\n";
      return 1;
    }
    fallbacks = af.fallbackSteps();
    mesh = af.takeMesh();
  }
  std::sort(meshTimes.begin(), meshTimes.end());
  std::sort(meshCpuTimes.begin(), meshCpuTimes.end());
  const double meshSeconds = meshTimes[meshTimes.size() / 2];
  const double meshCpuSeconds = meshCpuTimes[meshCpuTimes.size() / 2];
  const double peakAfterMesh = peakRssBytes();
  if (verify) {
    const TopologyReport report = verifyTopology(mesh, domain);
    if (!report.ok()) {
      std::cerr << "bench_af: " << report.summary() << "\n";
      return 1;
    }
  }
  const nlohmann::ordered_json raw = quality(mesh);
  const auto cleanupStart = std::chrono::steady_clock::now();
  lightCleanup(mesh);
  const double cleanupSeconds = seconds(cleanupStart);
  const nlohmann::ordered_json cleaned = quality(mesh);
  const double triangles = mesh.numTriangles();

  const nlohmann::ordered_json out = {
      {"h", h},
      {"index", index},
      {"size", sizing},
      {"triangles", mesh.numTriangles()},
      {"vertices", mesh.numPoints()},
      {"fallback_steps", fallbacks},
      {"seconds", {{"sizing", sizingSeconds}, {"mesh", meshSeconds}, {"cleanup", cleanupSeconds}}},
      {"mesh_seconds_all", meshTimes},
      {"mesh_cpu_seconds", meshCpuSeconds},
      {"triangles_per_second", triangles / meshSeconds},
      {"triangles_per_cpu_second", triangles / meshCpuSeconds},
      {"peak_rss_bytes", peakRssBytes()},
      {"mesh_bytes_per_triangle", (peakAfterMesh - baseline) / triangles},
      {"peak_bytes_per_triangle", peakRssBytes() / triangles},
      {"quality_raw", raw},
      {"quality_cleaned", cleaned}};
  std::cout << out.dump() << std::endl;
  return 0;
}
