#pragma once

// A hint that a big array be backed by transparent huge pages: its first touch then costs one
// fault per 2 MB instead of one per 4 KB, which on a virtual machine is most of the time spent
// filling a fresh array. Only the whole huge pages inside the array are advised. Where the system
// has no such hint, or declines it, nothing changes.
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace fm {

inline void adviseHugePages(const void* data, std::size_t bytes) {
#if defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHugePage = std::uintptr_t{1} << 21;
  const auto start = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (start + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t end = (start + bytes) & ~(kHugePage - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

// The array's whole capacity: call it after reserve, before the array is filled.
template <class T>
void adviseHugePages(const std::vector<T>& array) {
  adviseHugePages(array.data(), array.capacity() * sizeof(T));
}

// array = n copies of value, its storage advised first when it has to grow: for the big
// scratch arrays a whole-mesh pass fills once.
template <class T>
void assignWithHugePages(std::vector<T>& array, std::size_t n, const T& value) {
  if (array.capacity() < n) {
    std::vector<T>().swap(array);
    array.reserve(n);
    adviseHugePages(array);
  }
  array.assign(n, value);
}

}  // namespace fm
