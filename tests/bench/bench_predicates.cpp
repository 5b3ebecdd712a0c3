// Nanoseconds per call of orient2d and incircle on random and on near-degenerate inputs, with the
// plain floating-point determinants as the baseline. Each figure is the median of 7 timed runs of
// processor time, so time spent descheduled on a shared machine does not count.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <random>
#include <vector>

#include "core/geometry/predicates.h"

using fm::Vec2;

namespace {

constexpr std::size_t kTuples = 1 << 16;
constexpr int kRuns = 7;
constexpr double kSecondsPerRun = 0.2;

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1p-53; }
  std::int64_t integer(std::int64_t low, std::int64_t high) {
    return low + static_cast<std::int64_t>(engine_() % static_cast<std::uint64_t>(high - low + 1));
  }

 private:
  std::mt19937_64 engine_;
};

double plainIncircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double adx = a.x() - d.x(), ady = a.y() - d.y();
  const double bdx = b.x() - d.x(), bdy = b.y() - d.y();
  const double cdx = c.x() - d.x(), cdy = c.y() - d.y();
  return (adx * adx + ady * ady) * (bdx * cdy - bdy * cdx) +
         (bdx * bdx + bdy * bdy) * (cdx * ady - cdy * adx) +
         (cdx * cdx + cdy * cdy) * (adx * bdy - ady * bdx);
}

// Points in groups of `arity`, one group per call.
using PointSet = std::vector<Vec2>;

PointSet randomPoints(Random& random, std::size_t count) {
  PointSet points(count);
  for (Vec2& p : points) p = Vec2(random.unit(), random.unit());
  return points;
}

// c a rounded point of the segment ab: orient2d's filter cannot decide these.
PointSet nearCollinear(Random& random) {
  PointSet points;
  for (std::size_t i = 0; i < kTuples; ++i) {
    const Vec2 a(random.unit(), random.unit()), b(random.unit(), random.unit());
    points.insert(points.end(), {a, b, a + random.unit() * (b - a)});
  }
  return points;
}

// Three lattice points of one line: exactly collinear, decided by the exact stage's first step.
PointSet exactlyCollinear(Random& random) {
  PointSet points;
  for (std::size_t i = 0; i < kTuples; ++i) {
    const auto x0 = static_cast<double>(random.integer(-1000, 1000));
    const auto y0 = static_cast<double>(random.integer(-1000, 1000));
    const auto p = static_cast<double>(random.integer(1, 9)),
               q = static_cast<double>(random.integer(-9, 9));
    for (int k = 0; k < 3; ++k) {
      const auto t = static_cast<double>(random.integer(-100, 100));
      points.emplace_back(x0 + t * p, y0 + t * q);
    }
  }
  return points;
}

// Four rounded points of the unit circle: incircle's filter cannot decide these.
PointSet nearCocircular(Random& random) {
  PointSet points;
  for (std::size_t i = 0; i < 4 * kTuples; ++i) {
    const double angle = 6.283185307179586 * random.unit();
    points.emplace_back(std::cos(angle), std::sin(angle));
  }
  return points;
}

// Coordinates from 1e-300 to 1e300 in one call: the big-integer fallback.
PointSet mixedMagnitudes(Random& random, std::size_t count) {
  PointSet points(count);
  for (Vec2& p : points) {
    p = Vec2(std::ldexp(random.unit(), static_cast<int>(random.integer(-1000, 1000))),
             std::ldexp(random.unit(), static_cast<int>(random.integer(-1000, 1000))));
  }
  return points;
}

// Keeps the results alive so the timed calls are not optimised away.
volatile double resultSink = 0.0;

// The median over kRuns of the nanoseconds per call of f on consecutive groups of points.
template <int Arity, typename F>
double nanosecondsPerCall(const PointSet& points, F f) {
  const std::size_t calls = points.size() / Arity;
  const auto timePasses = [&](std::size_t passes) {
    const std::clock_t start = std::clock();
    double sum = 0.0;
    for (std::size_t pass = 0; pass < passes; ++pass) {
      for (std::size_t i = 0; i < calls; ++i) {
        const Vec2* group = &points[Arity * i];
        if constexpr (Arity == 3) {
          sum += fm::sign(f(group[0], group[1], group[2]));
        } else {
          sum += fm::sign(f(group[0], group[1], group[2], group[3]));
        }
      }
    }
    resultSink = resultSink + sum;
    return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  };
  // Enough passes over the points for one run to take about kSecondsPerRun.
  std::size_t passes = 1;
  double seconds = timePasses(passes);
  while (seconds < kSecondsPerRun / 4) seconds = timePasses(passes *= 4);
  passes = std::max<std::size_t>(
      1, static_cast<std::size_t>(static_cast<double>(passes) * kSecondsPerRun / seconds));
  std::array<double, kRuns> perCall{};
  for (double& ns : perCall) ns = timePasses(passes) * 1e9 / static_cast<double>(passes * calls);
  std::sort(perCall.begin(), perCall.end());
  return perCall[kRuns / 2];
}

void report(const char* predicate, const char* workload, double ns) {
  std::printf("%-10s %-46s %9.2f\n", predicate, workload, ns);
}

}  // namespace

int main() {
  Random random(2024);
  const PointSet uniform3 = randomPoints(random, 3 * kTuples);
  const PointSet uniform4 = randomPoints(random, 4 * kTuples);
  const PointSet collinearish = nearCollinear(random);
  const PointSet collinear = exactlyCollinear(random);
  const PointSet cocircularish = nearCocircular(random);
  const PointSet mixed3 = mixedMagnitudes(random, 3 * 4096);
  const PointSet mixed4 = mixedMagnitudes(random, 4 * 4096);

  const auto plainOrient = [](const Vec2& a, const Vec2& b, const Vec2& c) {
    return fm::cross(a, b, c);
  };
  const auto orient = [](const Vec2& a, const Vec2& b, const Vec2& c) {
    return fm::orient2d(a, b, c);
  };
  const auto plainInCircle = [](const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    return plainIncircle(a, b, c, d);
  };
  const auto inCircle = [](const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    return fm::incircle(a, b, c, d);
  };

  std::printf("%-10s %-46s %9s\n", "predicate", "input", "ns/call");
  report("plain", "orient2d determinant, random", nanosecondsPerCall<3>(uniform3, plainOrient));
  report("orient2d", "random in the unit square", nanosecondsPerCall<3>(uniform3, orient));
  report("orient2d", "near-collinear (rounded points of a segment)",
         nanosecondsPerCall<3>(collinearish, orient));
  report("orient2d", "exactly collinear (lattice)", nanosecondsPerCall<3>(collinear, orient));
  report("orient2d", "1e-300 to 1e300 in one call", nanosecondsPerCall<3>(mixed3, orient));
  report("plain", "incircle determinant, random", nanosecondsPerCall<4>(uniform4, plainInCircle));
  report("incircle", "random in the unit square", nanosecondsPerCall<4>(uniform4, inCircle));
  report("incircle", "near-cocircular (rounded points of a circle)",
         nanosecondsPerCall<4>(cocircularish, inCircle));
  report("incircle", "1e-300 to 1e300 in one call", nanosecondsPerCall<4>(mixed4, inCircle));
  return 0;
}
