#pragma once
// What a run cost, in the units users think in.
#include <cstdint>

namespace sfrdem {

struct RunStatistics {
  std::uint64_t steps = 0;
  std::uint64_t particle_steps = 0;
  std::uint64_t rebuilds = 0;
  double wall_seconds = 0.0;          // inside step(), including rebuilds
  // CPU time of the whole process (every thread) spent inside step(): the cost that other processes
  // sharing the cores do not inflate, as they inflate wall time.
  double cpu_seconds = 0.0;
  double rebuild_seconds = 0.0;
  // The first half of the step (kick, drift, clearing forces); inside run() every step but the first
  // does it in the force pass of the step before, which counts it there.
  double integrate_seconds = 0.0;
  double force_seconds = 0.0;         // pairs, walls, gravity and the second half kick
  std::uint64_t touching_pairs = 0;   // at the last step
  std::uint64_t listed_pairs = 0;     // at the last rebuild
  std::uint64_t wall_contacts = 0;    // at the last step

  double particle_steps_per_second() const { return wall_seconds > 0 ? particle_steps / wall_seconds : 0.0; }
};

}  // namespace sfrdem
