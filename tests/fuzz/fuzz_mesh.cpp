// Fuzz target: a .poly domain from arbitrary bytes, validated (and repaired when refused); when
// valid, meshed by every algorithm (runs limited to 20,000 triangles so that an input is quick),
// and every mesh must pass verifyTopology. A crash, a hang, an exception other than FormatError
// or a wrong mesh (abort) is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/domain/repair.h"
#include "core/domain/validate.h"
#include "core/io/file_io.h"
#include "core/io/format_error.h"
#include "core/mesh/verify_topology.h"
#include "core/pipeline/mesh_pipeline.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  static const std::string path = "/tmp/frontmesh_fuzz_mesh_" + std::to_string(getpid()) + ".poly";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  fm::Domain domain;
  try {
    domain = fm::readFile(path).domain;
  } catch (const fm::FormatError&) {
    return 0;
  }
  if (domain.vertices.size() > 2000) return 0;
  if (fm::hasErrors(fm::validate(domain))) {
    // What validate refuses goes through the repair; a repaired domain it reports valid must be
    // valid, and is meshed as any other.
    fm::RepairResult repaired = fm::repairDomain(domain);
    if (fm::hasErrors(repaired.remaining)) return 0;
    if (fm::hasErrors(fm::validate(repaired.domain))) {
      std::fprintf(stderr, "repair: reported valid, but validate refuses the result\n");
      std::abort();
    }
    domain = std::move(repaired.domain);
  }
  for (fm::Algorithm algorithm : fm::allAlgorithms()) {
    fm::MeshOptions options;
    options.algorithm = algorithm;
    options.maxTriangles = 20000;
    // Ruppert at an input angle of 1e-5 degrees may spend its whole automatic budget (a million
    // points, 2 s in a release build) before it says so: a fuzzed input stays quick with less.
    options.delaunay.steinerBudget = 100000;
    options.threads = 1;
    const fm::MeshResult result = fm::meshDomain(domain, options);
    if (!result.ok()) continue;  // a refused or failed run says why; it is not a wrong mesh
    const fm::TopologyReport report = fm::verifyTopology(result.mesh, domain);
    if (!report.ok()) {
      std::fprintf(stderr, "%s: wrong mesh: %s\n",
                   std::string(fm::algorithmName(algorithm)).c_str(), report.summary().c_str());
      std::abort();
    }
  }
  return 0;
}
