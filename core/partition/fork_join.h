#pragma once

#include <tbb/parallel_invoke.h>

#include <utility>

// What oneTBB's scheduler guarantees, said to ThreadSanitizer: what a thread wrote before it
// started parallel work happens before that work, and the work happens before the join that waits
// for it. Debian's libtbb is not built with TSan, so TSan cannot see the scheduler's own
// synchronisation and would report every hand-over across a spawn or a join as a race. Without
// TSan these compile to nothing.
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

// One fork and its join: fork() before spawning, start() first and end() last in each task,
// join() after waiting for them.
class ForkJoin {
 public:
#ifdef FRONTMESH_TSAN
  void fork() {
    __tsan_release(this);
  }
  void start() {
    __tsan_acquire(this);
  }
  void end() {
    __tsan_release(this);
  }
  void join() {
    __tsan_acquire(this);
  }
#else
  void fork() {}
  void start() {}
  void end() {}
  void join() {}
#endif
};

// tbb::parallel_invoke of two functions, with its fork and join told to TSan.
template <class First, class Second>
void parallelInvoke(First&& first, Second&& second) {
  ForkJoin sync;
  sync.fork();
  tbb::parallel_invoke(
      [&] {
        sync.start();
        first();
        sync.end();
      },
      [&] {
        sync.start();
        second();
        sync.end();
      });
  sync.join();
}

}  // namespace fm
