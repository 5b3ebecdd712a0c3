#pragma once

// The size arguments bench_af and bench_dc share: the boundary spacing h of the unit square minus
// a circle of radius kRadius, given directly (--h H) or as about N triangles (--triangles N), and
// the size field over it (--size auto|uniform).
#include <cmath>
#include <numbers>
#include <string>

namespace fm::bench {

constexpr double kRadius = 0.25;
constexpr double kArea = 1.0 - std::numbers::pi * kRadius * kRadius;

struct SizeArguments {
  double h = 0.0;
  std::string sizing = "auto";

  // Takes argv[i] (and its value, advancing i) when it is a size argument; `value` fetches the
  // next argument or exits with a usage error. Returns whether it was one.
  template <class NextValue>
  bool take(const std::string& arg, NextValue&& value) {
    if (arg == "--triangles") {
      h = std::sqrt(kArea / (0.4330127018922193 * std::stod(value())));  // sqrt(3)/4 h^2 each
    } else if (arg == "--h") {
      h = std::stod(value());
    } else if (arg == "--size") {
      sizing = value();
    } else {
      return false;
    }
    return true;
  }
};

}  // namespace fm::bench
