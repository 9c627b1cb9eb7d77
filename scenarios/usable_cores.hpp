#pragma once
// How many cores this process may run on: its CPU affinity (taskset, a Slurm allocation's cpuset),
// not the machine's count. The default thread count of `sfrdem run` and of a sweep's cases.
#include <sched.h>

#include <algorithm>
#include <thread>

namespace sfrdem::scenarios {

inline int usable_cores() {
  cpu_set_t set;
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace sfrdem::scenarios
