// What GCC's OpenMP runtime guarantees, told to ThreadSanitizer (compiled only in a ThreadSanitizer
// build, -DSFRDEM_TSAN=ON). libgomp is not instrumented: its threads wait for work and for one another
// on futexes the sanitizer does not see, so it cannot know that a parallel region's threads start
// after what the thread that opened the region did before (the fork), that a barrier puts every
// thread's work before it ahead of every thread's work after it, or that the opening thread goes on
// only after every thread's work (the join), and it reports as races the accesses those guarantees
// order. This file puts itself in front of the runtime's entry points that order threads in the
// engine's regions (parallel.cpp: GOMP_parallel; GOMP_loop_end, which ends a work-sharing loop without
// nowait; GOMP_barrier, for an explicit barrier) and states each guarantee where the runtime gives it,
// and no more, so that no race is hidden. The other entry points GCC emits there need nothing: the
// loops' start and next hand a thread indices, not memory, and GOMP_loop_end_nowait orders nothing.
// A construct not covered here (single, critical, a reduction) would show as reports, not silence.
// (oneTBB needs none of this: the ThreadSanitizer build links a oneTBB built with the sanitizer,
// tools/build-onetbb-tsan.sh.)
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

// One parallel region: its body, and the tokens its order is stated on. Fork, join and barriers
// each have their own, so that no thread acquires more than the runtime gives it: a thread that has
// just passed barrier k must not pick up a faster thread's release at barrier k + 1 or at the join.
// Two barrier tokens, used in turn, suffice: no thread can reach barrier k + 2 before every thread
// has reached barrier k + 1.
struct Region {
  Body body;
  void* data;
  char fork = 0, join = 0, barrier[2] = {0, 0};
};

// The region this thread works in, and how many of its barriers it has passed (no nesting here).
struct Place {
  Region* region = nullptr;
  unsigned barriers = 0;
};
thread_local Place place;

void run_in_region(void* argument) {
  auto* region = static_cast<Region*>(argument);
  const Place outer = place;
  place = {region, 0};
  __tsan_acquire(&region->fork);
  region->body(region->data);
  __tsan_release(&region->join);
  place = outer;
}

// A barrier of the current region: everything before it on every thread, before everything after it.
template <class Barrier>
void ordered_barrier(Barrier barrier) {
  void* token = place.region ? &place.region->barrier[place.barriers++ % 2] : nullptr;
  if (token) __tsan_release(token);
  barrier();
  if (token) __tsan_acquire(token);
}

}  // namespace

extern "C" {

void GOMP_parallel(Body body, void* data, unsigned threads, unsigned flags) {
  static const auto real = runtime_entry<void (*)(Body, void*, unsigned, unsigned)>("GOMP_parallel");
  Region region{body, data};
  __tsan_release(&region.fork);  // the opening thread's work, the region's shared data among it
  real(run_in_region, &region, threads, flags);
  __tsan_acquire(&region.join);  // every thread's work in the region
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
