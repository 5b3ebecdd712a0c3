// Throughput of each improvement operation on a perturbed mesh of about a million triangles.
//
//   bench_improve [--size N] [--runs R]
//
// The mesh is an N x N grid of equilateral-triangle pairs (default N = 708: 1,002,528 triangles)
// with every interior vertex jittered by up to 0.45 of its shortest edge. Each operation runs R
// times (default 5) on a fresh copy; the median wall time is reported, including the
// operation's own set-up (vertex stars, edge stack), with the median processor time of the
// process beside it (the two differ when the machine is shared). One JSON object per line.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/improve/edge_flipping.h"
#include "core/improve/mesh_cleanup.h"
#include "core/improve/smoothing.h"
#include "support/test_meshes.h"

using namespace fm;

namespace {

struct Result {
  double seconds = 0;
  double cpuSeconds = 0;
  ImproveCounts counts;
  std::int64_t steps = 0;
};

Result timeOnce(const TriMesh& original, const std::function<ImproveOperation*(TriMesh)>& make) {
  TriMesh mesh = original;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpuStart = std::clock();
  std::unique_ptr<ImproveOperation> operation(make(std::move(mesh)));
  const RunOutcome outcome = runToEnd(*operation);
  Result r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.cpuSeconds = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  r.counts = operation->counts();
  r.steps = outcome.steps;
  return r;
}

void bench(const char* name, const TriMesh& mesh, int runs,
           const std::function<ImproveOperation*(TriMesh)>& make) {
  std::vector<Result> results;
  for (int i = 0; i < runs; ++i) results.push_back(timeOnce(mesh, make));
  std::sort(results.begin(), results.end(),
            [](const Result& a, const Result& b) { return a.seconds < b.seconds; });
  const Result& median = results[results.size() / 2];
  std::vector<double> cpu;
  for (const Result& r : results) cpu.push_back(r.cpuSeconds);
  std::sort(cpu.begin(), cpu.end());
  std::printf(
      "{\"operation\": \"%s\", \"triangles\": %d, \"runs\": %d, \"median_seconds\": %.4f, "
      "\"min_seconds\": %.4f, \"max_seconds\": %.4f, \"median_cpu_seconds\": %.4f, "
      "\"triangles_per_second\": %.0f, "
      "\"steps\": %lld, \"moves\": %lld, \"flips\": %lld, \"collapses\": %lld, "
      "\"vertex_removals\": %lld}\n",
      name, mesh.numTriangles(), runs, median.seconds, results.front().seconds,
      results.back().seconds, cpu[cpu.size() / 2], mesh.numTriangles() / median.seconds,
      static_cast<long long>(median.steps), static_cast<long long>(median.counts.moves),
      static_cast<long long>(median.counts.flips), static_cast<long long>(median.counts.collapses),
      static_cast<long long>(median.counts.vertexRemovals));
  std::fflush(stdout);
}

ImproveOperation* oneSweep(TriMesh mesh, SmoothingMethod method) {
  SmoothingOptions options;
  options.method = method;
  options.iterations = 1;
  return new Smoothing(std::move(mesh), options);
}

ImproveOperation* flipPass(TriMesh mesh, FlipCriterion criterion) {
  FlipOptions options;
  options.criterion = criterion;
  return new EdgeFlipping(std::move(mesh), options);
}

}  // namespace

int main(int argc, char** argv) {
  int size = 708, runs = 5;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--size")) size = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--runs")) runs = std::atoi(argv[i + 1]);
  }
  TriMesh mesh = test::equilateralStrip(size, size, 1.0);
  test::jitterInterior(mesh, 0.45, 2024);
  mesh.buildAdjacency();

  for (SmoothingMethod method :
       {SmoothingMethod::Laplace, SmoothingMethod::Smart, SmoothingMethod::Weighted,
        SmoothingMethod::Optimize, SmoothingMethod::Spring}) {
    const std::string name = std::string(smoothingMethodName(method)) + " sweep";
    bench(name.c_str(), mesh, runs, [method](TriMesh m) { return oneSweep(std::move(m), method); });
  }
  for (FlipCriterion criterion : {FlipCriterion::Delaunay, FlipCriterion::MaxMinAngle,
                                  FlipCriterion::MinMaxAngle, FlipCriterion::Valence}) {
    const std::string name = std::string(flipCriterionName(criterion)) + " flip pass";
    bench(name.c_str(), mesh, runs,
          [criterion](TriMesh m) { return flipPass(std::move(m), criterion); });
  }
  bench("cleanup", mesh, runs, [](TriMesh m) { return new MeshCleanup(std::move(m)); });
  return 0;
}
