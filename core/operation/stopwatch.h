#pragma once

#include <chrono>

namespace fm {

// Seconds of wall time since `start`, for the phase timings of --stats and the reports.
inline double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace fm
