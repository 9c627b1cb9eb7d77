#pragma once
// Refuses, at validation, a scene that cannot fit: more particles than the engine can index, more
// memory than the machine has, or a cost no machine finishes. A typo such as particles.count = 1e12
// stops with what it would need, before anything is allocated or written.
#include "io/config.hpp"

#include <string>

namespace sfrdem::scenarios {

// Memory budgeted per particle: the engine's state and neighbour list (about 330..420 bytes measured,
// bench/README.md) with room for the scene's outputs and the rebuild's scratch.
inline constexpr double kPlannedBytesPerParticle = 1000.0;

// io::ConfigError on `key` when `particles` cannot be simulated here.
void check_particles_fit(const io::Config& config, const std::string& key, double particles);
// io::ConfigError (no key: the whole scene) when the run's particle-steps are beyond any machine.
void check_cost_is_finite(const io::Config& config, double particle_steps);

}  // namespace sfrdem::scenarios
