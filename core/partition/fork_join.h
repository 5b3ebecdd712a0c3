#pragma once

#include <tbb/parallel_invoke.h>

#include <cstddef>
#include <utility>

// Fork and join on oneTBB, said to ThreadSanitizer: what a thread wrote before it started
// parallel work happens before that work, and the work happens before the join that waits for
// it. Debian's libtbb is not built with TSan, so TSan cannot see the scheduler's own
// synchronisation and would report every hand-over across a spawn or a join as a race. Without
// TSan the annotations compile to nothing.
//
// One sync object serves every fork and join: a task must acquire before it reads anything,
// even the captures of its own closure, so the address it acquires cannot come from memory. That
// can add an order TBB does not give between two tasks of different forks that run one after the
// other (the first's end, then the second's start), so a race between such tasks may go unseen;
// races between the threads of one fork, and with the forking thread, are still reported.
#if defined(__SANITIZE_THREAD__)
#define FRONTMESH_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define FRONTMESH_TSAN 1
#endif
#endif

#ifdef FRONTMESH_TSAN
extern "C" void __tsan_acquire(void* address);
extern "C" void __tsan_release(void* address);
#endif

namespace fm {

namespace detail {
inline char forkJoinSync;
#ifdef FRONTMESH_TSAN
inline void forkJoinRelease() {
  __tsan_release(&forkJoinSync);
}
inline void forkJoinAcquire() {
  __tsan_acquire(&forkJoinSync);
}
#else
inline void forkJoinRelease() {}
inline void forkJoinAcquire() {}
#endif
}  // namespace detail

// tbb::parallel_invoke of two functions, its fork and join told to TSan.
template <class First, class Second>
void parallelInvoke(First&& first, Second&& second) {
  // The closures are made before the release: the tasks read them.
  const auto runFirst = [&] {
    detail::forkJoinAcquire();
    first();
    detail::forkJoinRelease();
  };
  const auto runSecond = [&] {
    detail::forkJoinAcquire();
    second();
    detail::forkJoinRelease();
  };
  detail::forkJoinRelease();
  tbb::parallel_invoke(runFirst, runSecond);
  detail::forkJoinAcquire();
}

// body(begin, end) over [begin, end) in pieces of at most `grain`, split in halves with
// parallelInvoke (no copies of the body, so nothing is handed over unseen).
template <class Body>
void parallelForRange(size_t begin, size_t end, size_t grain, const Body& body) {
  if (end - begin <= grain) {
    if (end > begin) body(begin, end);
    return;
  }
  const size_t middle = begin + (end - begin) / 2;
  parallelInvoke([&] { parallelForRange(begin, middle, grain, body); },
                 [&] { parallelForRange(middle, end, grain, body); });
}

}  // namespace fm
