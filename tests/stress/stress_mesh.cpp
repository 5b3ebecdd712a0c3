// The stress suite: random domains of every family (support/random_domain_families.h) meshed by
// every algorithm the mesher factory offers, each result checked by verifyTopology. A failed run
// or a wrong mesh is written out as a .poly reproducer, with the reason in failures.txt.
//
// What fails the suite: a wrong mesh handed on as a result (the pipeline's own check is meant to
// make that impossible; this one is independent of it), and any failed run, on every family,
// the near-degenerate ones (nearly-linear, ulp-apart, graded) included: a --long run of 10,003
// domains per algorithm passes them all.
//
//   stress_mesh [--long] [--count N] [--seed S] [--triangles T] [--out DIR]
//
// The default (ctest) meshes 504 domains per algorithm; --long meshes 10,003 (7 families, round
// up to whole rounds). Exit 0 when every case passed, 1 otherwise, 2 on bad arguments.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "core/domain/validate.h"
#include "core/io/triangle_format.h"
#include "core/mesh/verify_topology.h"
#include "core/pipeline/mesh_options.h"
#include "core/pipeline/mesh_pipeline.h"
#include "support/random_domain_families.h"

using namespace fm;
using fm::testing::DomainFamily;

namespace {

struct Arguments {
  int count = 500;
  std::uint64_t seed = 1;
  int triangles = 600;
  std::string out = "stress-failures";
};

struct Tally {
  int meshed = 0;
  int failed = 0;   // runs that ended with an error
  int wrong = 0;    // results handed on that verifyTopology refuses
  int refused = 0;  // drawn domains validate() refused (rounding at huge offsets)
  std::int64_t triangles = 0;
  double seconds = 0.0;
};

bool parse(int argc, char** argv, Arguments& args) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--long") {
      args.count = 10000;
    } else if (a == "--count" || a == "--seed" || a == "--triangles" || a == "--out") {
      const char* v = value();
      if (!v) return false;
      if (a == "--count") args.count = std::atoi(v);
      if (a == "--seed") args.seed = std::strtoull(v, nullptr, 10);
      if (a == "--triangles") args.triangles = std::atoi(v);
      if (a == "--out") args.out = v;
    } else {
      return false;
    }
  }
  return args.count > 0 && args.triangles > 0;
}

MeshOptions optionsFor(Algorithm algorithm) {
  MeshOptions options;
  options.algorithm = algorithm;
  // Small leaves, so that a domain of a few hundred triangles is cut, merged and stitched.
  options.partition.leafTriangles = 100;
  return options;
}

// Empty when the run made a right mesh; else why not. `wrong`: a result handed on that is wrong.
std::string problemOf(const MeshResult& result, const Domain& domain, bool& wrong) {
  wrong = false;
  if (!result.ok()) {
    const char* status[] = {"ok", "invalid domain", "failed", "cancelled"};
    std::string why = status[static_cast<int>(result.status)];
    if (result.error) why += ": " + result.error->message;
    if (result.status == MeshResult::Status::InvalidDomain)
      for (const DomainIssue& issue : result.issues)
        if (issue.severity == DomainIssue::Severity::Error) {
          why += ": " + issue.message(domain.idBase);
          break;
        }
    return why;
  }
  const TopologyReport report = verifyTopology(result.mesh, domain);
  wrong = !report.ok();
  return wrong ? "a wrong mesh handed on: " + report.summary(3) : std::string();
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  if (!parse(argc, argv, args)) {
    std::fprintf(
        stderr, "usage: stress_mesh [--long] [--count N] [--seed S] [--triangles T] [--out DIR]\n");
    return 2;
  }
  const int rounds = (args.count + testing::kDomainFamilies - 1) / testing::kDomainFamilies;
  std::filesystem::create_directories(args.out);
  std::ofstream failures(args.out + "/failures.txt");
  std::map<std::pair<int, int>, Tally> tallies;  // (algorithm, family)
  int failedCases = 0;
  for (int round = 0; round < rounds; ++round)
    for (int f = 0; f < testing::kDomainFamilies; ++f) {
      const auto family = static_cast<DomainFamily>(f);
      const std::uint64_t seed = args.seed + static_cast<std::uint64_t>(round);
      const testing::RandomDomain drawn = testing::familyDomain(family, seed, args.triangles);
      const std::string name =
          std::string(testing::domainFamilyName(family)) + "-" + std::to_string(seed);
      const bool refused = hasErrors(validate(drawn.domain));
      for (Algorithm algorithm : allAlgorithms()) {
        Tally& tally = tallies[{static_cast<int>(algorithm), f}];
        std::string problem;
        bool wrong = false;
        if (refused && family == DomainFamily::Scaled) {
          ++tally.refused;
          continue;
        }
        if (refused) {
          problem = "the generator drew a domain validate() refuses";
        } else {
          const auto start = std::chrono::steady_clock::now();
          const MeshResult result = meshDomain(drawn.domain, optionsFor(algorithm));
          tally.seconds +=
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          tally.triangles += result.mesh.numTriangles();
          problem = problemOf(result, drawn.domain, wrong);
        }
        ++tally.meshed;
        if (problem.empty()) continue;
        ++(wrong ? tally.wrong : tally.failed);
        ++failedCases;
        const std::string file =
            args.out + "/" + name + "-" + std::string(algorithmName(algorithm)) + ".poly";
        writePoly(file, drawn.domain);
        failures << "FAIL " << file << ": " << drawn.description << ": " << problem << "\n";
        std::fprintf(stderr, "FAIL %s (%s): %s\n", file.c_str(), drawn.description.c_str(),
                     problem.c_str());
      }
    }

  std::printf("%-4s %-14s %8s %8s %8s %8s %12s %9s\n", "alg", "family", "meshed", "failed", "wrong",
              "refused", "triangles", "seconds");
  for (Algorithm algorithm : allAlgorithms()) {
    Tally total;
    for (int f = 0; f < testing::kDomainFamilies; ++f) {
      const Tally& t = tallies[{static_cast<int>(algorithm), f}];
      std::printf("%-4s %-14s %8d %8d %8d %8d %12lld %9.2f\n",
                  std::string(algorithmName(algorithm)).c_str(),
                  testing::domainFamilyName(static_cast<DomainFamily>(f)), t.meshed, t.failed,
                  t.wrong, t.refused, static_cast<long long>(t.triangles), t.seconds);
      total.meshed += t.meshed;
      total.failed += t.failed;
      total.wrong += t.wrong;
      total.refused += t.refused;
      total.triangles += t.triangles;
      total.seconds += t.seconds;
    }
    std::printf("%-4s %-14s %8d %8d %8d %8d %12lld %9.2f\n",
                std::string(algorithmName(algorithm)).c_str(), "all", total.meshed, total.failed,
                total.wrong, total.refused, static_cast<long long>(total.triangles), total.seconds);
  }
  std::printf("%d failures; reproducers of every failure in %s (failures.txt says why)\n",
              failedCases, args.out.c_str());
  return failedCases == 0 ? 0 : 1;
}
