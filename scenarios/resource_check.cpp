#include "scenarios/resource_check.hpp"

#include "engine/neighbor_list.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>

namespace sfrdem::scenarios {

namespace {
double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : INFINITY;
}
}  // namespace

void check_particles_fit(const io::Config& config, const std::string& key, double particles) {
  const double needed = particles * kPlannedBytesPerParticle;
  if (!(particles <= static_cast<double>(NeighborList::kMaxParticles)))
    config.error(key, fmt::format("{:.4g} particles are more than the engine indexes ({}); they would need about "
                                  "{:.3g} GB of memory",
                                  particles, NeighborList::kMaxParticles, needed / 1e9));
  if (const double have = physical_memory_bytes(); needed > have)
    config.error(key, fmt::format("{:.4g} particles need about {:.3g} GB of memory ({:.0f} bytes each); this "
                                  "machine has {:.3g} GB",
                                  particles, needed / 1e9, kPlannedBytesPerParticle, have / 1e9));
}

void check_cost_is_finite(const io::Config& config, double particle_steps) {
  // 1e17 particle-steps: three centuries at 1e7 particle-steps/s, this engine's speed on a workstation.
  constexpr double kLimit = 1e17, kNominalSpeed = 1e7;
  if (!(particle_steps <= kLimit))
    config.error("", fmt::format("the run would take {:.3g} particle-steps, about {:.3g} years at {:.0e} "
                                 "particle-steps/s: check the particle count, the step and the durations",
                                 particle_steps, particle_steps / kNominalSpeed / 3.156e7, kNominalSpeed));
}

}  // namespace sfrdem::scenarios
