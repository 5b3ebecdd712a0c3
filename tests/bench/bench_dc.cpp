// Divide and conquer against the iterative advancing front on the unit square minus a circle of
// radius 0.25, its boundary pre-discretised at h (the domain of bench_af). Per repeat it runs the
// front, then divide and conquer on 1 thread and on 2 (interleaved, so that the load of a shared
// machine falls on all three alike), and prints one JSON line: median wall and CPU seconds of the
// mesh phase, quality, the quality of the leaf zones against the merge zones (by triangle tag),
// and whether 1 and 2 threads made the very same mesh. tests/bench/compare_dc.sh runs the sizes.
//
//   bench_dc --triangles N | --h H  [--size auto|uniform] [--leaf-size L] [--empty-zone W]
//            [--repeat R] [--verify] [--only af|dc1|dc2]
//
// --only runs that one alone (for a profile of it) and prints its timing without the comparison.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/size_arguments.h"
#include "core/domain/domain_topology.h"
#include "core/front/advancing_front.h"
#include "core/mesh/verify_topology.h"
#include "core/partition/divide_and_conquer.h"
#include "core/quality/quality_stats.h"
#include "core/quality/triangle_quality.h"
#include "core/sizing/domain_size_field.h"
#include "support/test_domains.h"

using namespace fm;

namespace {

// Process CPU time: with two threads it is the work done, against the wall clock's span.
double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Minor page faults of the process so far: first touches of fresh memory, a large share of the
// time of filling big arrays on a virtual machine.
double minorFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_minflt);
}

double seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// FNV-1a over the points' bits, the triangles and the tags: equal meshes, equal hashes.
std::uint64_t meshHash(const TriMesh& mesh) {
  std::uint64_t hash = 1469598103934665603ull;
  auto mix = [&hash](const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
  };
  mix(mesh.points.data(), mesh.points.size() * sizeof(Vec2));
  mix(mesh.triangles.data(), mesh.triangles.size() * sizeof(Triangle));
  mix(mesh.tags.data(), mesh.tags.size() * sizeof(int));
  return hash;
}

struct Run {
  std::vector<double> wall, cpu, faults;
  nlohmann::ordered_json summary;
  std::uint64_t hash = 0;
};

nlohmann::ordered_json rhoSummary(const std::vector<double>& rho) {
  const QualitySummary q = summarizeQuality(rho, 0.5);
  return {{"triangles", rho.size()}, {"rho_mean", q.mean}, {"rho_min", q.min}, {"rho_p1", q.p1}};
}

void fail(const std::string& message) {
  std::cerr << "bench_dc: " << message << "\n";
  std::exit(1);
}

void check(const TriMesh& mesh, const Domain& domain, bool verify, const char* what) {
  if (!verify) return;
  const TopologyReport report = verifyTopology(mesh, domain);
  if (!report.ok()) fail(std::string(what) + ": " + report.summary());
}

}  // namespace

int main(int argc, char** argv) {
  bench::SizeArguments target;
  PartitionOptions partition;
  int repeat = 1;
  bool verify = false;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "bench_dc: " << arg << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (target.take(arg, next)) {
      continue;
    } else if (arg == "--leaf-size") {
      partition.leafTriangles = std::stod(next());
    } else if (arg == "--empty-zone") {
      partition.emptyZone = std::stod(next());
    } else if (arg == "--repeat") {
      repeat = std::max(1, std::stoi(next()));
    } else if (arg == "--verify") {
      verify = true;
    } else if (arg == "--only") {
      only = next();
      if (only != "af" && only != "dc1" && only != "dc2") {
        std::cerr << "bench_dc: --only takes af, dc1 or dc2, not " << only << "\n";
        return 2;
      }
    } else {
      std::cerr << "usage: bench_dc --triangles N | --h H [--size auto|uniform] [--leaf-size L] "
                   "[--empty-zone W] [--repeat R] [--verify] [--only af|dc1|dc2]\n";
      return 2;
    }
  }
  const double h = target.h;
  const std::string& sizing = target.sizing;
  if (!(h > 0)) {
    std::cerr << "bench_dc: give --triangles N or --h H\n";
    return 2;
  }
  const Domain domain = test::squareMinusCircle(h, bench::kRadius);
  const DomainTopology topology = analyseTopology(domain);
  SizeOptions sizeOptions;
  sizeOptions.automatic = sizing != "uniform";
  sizeOptions.h = h;
  const std::shared_ptr<const SizeField> size = makeSizeField(domain, topology, sizeOptions);

  Run af, dc[2];
  auto runs = [&only](const char* what) { return only.empty() || only == what; };
  for (int r = 0; r < repeat; ++r) {
    if (runs("af")) {
      const auto start = std::chrono::steady_clock::now();
      const double cpuStart = processCpuSeconds(), faultsStart = minorFaults();
      AdvancingFront mesher(domain, topology, size, FrontOptions{});
      const RunOutcome outcome = runToEnd(mesher);
      af.wall.push_back(seconds(start));
      af.cpu.push_back(processCpuSeconds() - cpuStart);
      af.faults.push_back(minorFaults() - faultsStart);
      if (!outcome.ok()) fail("the advancing front failed: " + outcome.error->message);
      if (r == 0) {
        const TriMesh& mesh = mesher.mesh();
        check(mesh, domain, verify, "advancing front");
        af.summary = rhoSummary(qualityValues(mesh, Metric::RadiusRatio));
      }
    }
    for (int threads = 1; threads <= 2; ++threads) {
      if (!runs(threads == 1 ? "dc1" : "dc2")) continue;
      Run& run = dc[threads - 1];
      const auto start = std::chrono::steady_clock::now();
      const double cpuStart = processCpuSeconds(), faultsStart = minorFaults();
      DivideAndConquer mesher(domain, topology, size, FrontOptions{}, partition, threads);
      const RunOutcome outcome = runToEnd(mesher);
      run.wall.push_back(seconds(start));
      run.cpu.push_back(processCpuSeconds() - cpuStart);
      run.faults.push_back(minorFaults() - faultsStart);
      if (!outcome.ok()) fail("divide and conquer failed: " + outcome.error->message);
      if (r > 0) continue;
      const TriMesh& mesh = mesher.mesh();
      check(mesh, domain, verify, "divide and conquer");
      run.hash = meshHash(mesh);
      const std::vector<double> rho = qualityValues(mesh, Metric::RadiusRatio);
      std::vector<double> leaf, merge;
      const PartitionTree& tree = mesher.tree();
      for (size_t t = 0; t < rho.size(); ++t)
        (tree.node(mesh.tags[t]).leaf() ? leaf : merge).push_back(rho[t]);
      run.summary = rhoSummary(rho);
      run.summary["mesh_hash"] = std::to_string(run.hash);
      run.summary["nodes"] = tree.size();
      run.summary["leaves"] = tree.leafCount();
      run.summary["leaf_zones"] = rhoSummary(leaf);
      run.summary["merge_zones"] = rhoSummary(merge);
    }
  }

  auto timing = [](const Run& run) {
    nlohmann::ordered_json out = run.summary;
    out["seconds"] = median(run.wall);
    out["cpu_seconds"] = median(run.cpu);
    out["seconds_all"] = run.wall;
    out["cpu_seconds_all"] = run.cpu;
    out["page_faults_all"] = run.faults;
    return out;
  };
  if (!only.empty()) {
    const Run& run = only == "af" ? af : dc[only == "dc1" ? 0 : 1];
    std::cout << nlohmann::ordered_json{{"h", h}, {"only", only}, {only, timing(run)}}.dump()
              << std::endl;
    return 0;
  }
  const double af1 = median(af.wall), dc1 = median(dc[0].wall), dc2 = median(dc[1].wall);
  const nlohmann::ordered_json out = {
      {"h", h},
      {"size", sizing},
      {"leaf_triangles", partition.leafTriangles},
      {"empty_zone", partition.emptyZone},
      {"repeat", repeat},
      {"af", timing(af)},
      {"dc_1_thread", timing(dc[0])},
      {"dc_2_threads", timing(dc[1])},
      {"dc1_over_af_time", dc1 / af1},
      {"speedup_2_over_1", dc1 / dc2},
      {"rho_mean_dc_minus_af",
       dc[0].summary["rho_mean"].get<double>() - af.summary["rho_mean"].get<double>()},
      {"same_mesh_1_and_2_threads", dc[0].hash == dc[1].hash}};
  std::cout << out.dump() << std::endl;
  return 0;
}
