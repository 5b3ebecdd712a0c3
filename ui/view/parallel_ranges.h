#pragma once

#include <functional>

namespace fm::ui {

// body(begin, end) over [0, count) in pieces of about `grain`, on all cores. For files that
// include Qt, which cannot include oneTBB (its headers use `emit`, a Qt keyword).
void parallelRanges(int count, int grain, const std::function<void(int begin, int end)>& body);

}  // namespace fm::ui
