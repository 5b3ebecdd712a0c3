#include "core/pipeline/mesh_options.h"

namespace fm {

const std::vector<Algorithm>& allAlgorithms() {
  static const std::vector<Algorithm> all{Algorithm::AdvancingFront, Algorithm::DivideAndConquer,
                                          Algorithm::ConstrainedDelaunay, Algorithm::Ruppert,
                                          Algorithm::Hybrid};
  return all;
}

std::string_view algorithmName(Algorithm a) {
  switch (a) {
    case Algorithm::AdvancingFront:
      return "af";
    case Algorithm::DivideAndConquer:
      return "dc";
    case Algorithm::ConstrainedDelaunay:
      return "cdt";
    case Algorithm::Ruppert:
      return "ruppert";
    case Algorithm::Hybrid:
      return "hybrid";
  }
  return "unknown";
}

std::optional<Algorithm> parseAlgorithm(std::string_view name) {
  for (Algorithm a : allAlgorithms())
    if (algorithmName(a) == name) return a;
  return std::nullopt;
}

}  // namespace fm
