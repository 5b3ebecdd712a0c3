// Times validate() and analyseTopology() on large domains: the median of several runs.
//   bench_validate [runs]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "core/domain/domain_topology.h"
#include "core/domain/validate.h"

using namespace fm;

namespace {

std::vector<Vec2> circle(Vec2 centre, double radius, int n) {
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    points.push_back(centre + radius * Vec2(std::cos(t), std::sin(t)));
  }
  return points;
}

// A 50 x 50 plate of round holes, 40 segments each: 100 004 segments spread evenly.
Domain plateWithHoles() {
  Domain d;
  d.addLoop({{0, 0}, {50, 0}, {50, 50}, {0, 50}});
  for (int i = 0; i < 50; ++i) {
    for (int j = 0; j < 50; ++j) {
      d.addLoop(circle({i + 0.5, j + 0.5}, 0.3, 40));
      d.holes.push_back({i + 0.5, j + 0.5});
    }
  }
  return d;
}

// One circle of 100 000 segments in a far field 1000 times larger: strongly graded.
Domain gradedCircle() {
  Domain d;
  d.addLoop({{-500, -500}, {500, -500}, {500, 500}, {-500, 500}});
  d.addLoop(circle({0, 0}, 0.5, 100000));
  d.holes.push_back({0, 0});
  return d;
}

double medianSeconds(int runs, const std::function<void()>& work) {
  std::vector<double> times;
  for (int r = 0; r < runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    work();
    times.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  struct Case {
    const char* name;
    Domain domain;
  };
  const Case cases[] = {{"plate with 2500 holes", plateWithHoles()},
                        {"graded circle in far field", gradedCircle()}};
  std::printf("%-28s %10s %12s %12s\n", "domain", "segments", "validate s", "topology s");
  for (const Case& c : cases) {
    size_t issues = 0;
    const double validateTime = medianSeconds(runs, [&] { issues = validate(c.domain).size(); });
    const double topologyTime = medianSeconds(runs, [&] { (void)analyseTopology(c.domain); });
    std::printf("%-28s %10zu %12.4f %12.4f%s\n", c.name, c.domain.segments.size(), validateTime,
                topologyTime, issues ? "  (unexpected issues)" : "");
  }
  std::printf("median of %d runs\n", runs);
  return 0;
}
