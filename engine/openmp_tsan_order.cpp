// What GCC's OpenMP runtime guarantees, told to ThreadSanitizer (compiled only in a ThreadSanitizer
// build, -DSFRDEM_TSAN=ON). libgomp is not instrumented: its threads wait for work and for one another
// on futexes the sanitizer does not see, so it cannot know that a parallel region's threads start
// after what the thread that opened the region did before (the fork), that a barrier puts every
// thread's work before it ahead of every thread's work after it, or that the opening thread goes on
// only after every thread's work (the join), and it reports as races the accesses those guarantees
// order. This file puts itself in front of the runtime's entry points that GCC emits for the
// engine's regions (parallel.cpp: GOMP_parallel, GOMP_barrier, GOMP_loop_end) and states each
// guarantee where the runtime gives it, and no more, so a race the sanitizer still reports is real.
// The sharing of loop iterations needs nothing: a thread is handed indices, not memory. (oneTBB needs
// none of this: the ThreadSanitizer build links a oneTBB built with the sanitizer, tools/run-tests.sh.)
#if defined(__SANITIZE_THREAD__)

#include <sanitizer/tsan_interface.h>

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>

namespace {

using Body = void (*)(void*);

template <class Function>
Function runtime_entry(const char* name) {
  void* entry = dlsym(RTLD_NEXT, name);
  if (!entry) {
    std::fprintf(stderr, "openmp_tsan_order: the OpenMP runtime has no %s\n", name);
    std::abort();
  }
  return reinterpret_cast<Function>(entry);
}

// One parallel region: its body, and the token its fork, barriers and join order the threads by.
struct Region {
  Body body;
  void* data;
};

thread_local Region* current_region = nullptr;  // the region this thread works in (no nesting here)

void run_in_region(void* argument) {
  auto* region = static_cast<Region*>(argument);
  Region* outer = current_region;
  current_region = region;
  __tsan_acquire(region);  // fork
  region->body(region->data);
  __tsan_release(region);  // join
  current_region = outer;
}

// A barrier of the current region: everything before it on every thread, before everything after it.
template <class Barrier>
void ordered_barrier(Barrier barrier) {
  void* token = current_region;
  if (token) __tsan_release(token);
  barrier();
  if (token) __tsan_acquire(token);
}

}  // namespace

extern "C" {

void GOMP_parallel(Body body, void* data, unsigned threads, unsigned flags) {
  static const auto real = runtime_entry<void (*)(Body, void*, unsigned, unsigned)>("GOMP_parallel");
  Region region{body, data};
  __tsan_release(&region);  // the opening thread's work, the region's shared data among it
  real(run_in_region, &region, threads, flags);
  __tsan_acquire(&region);  // every thread's work in the region
}

void GOMP_barrier() {
  static const auto real = runtime_entry<void (*)()>("GOMP_barrier");
  ordered_barrier(real);
}

// The end of a work-sharing loop without nowait is a barrier of the region.
void GOMP_loop_end() {
  static const auto real = runtime_entry<void (*)()>("GOMP_loop_end");
  ordered_barrier(real);
}

}  // extern "C"

#endif  // __SANITIZE_THREAD__
