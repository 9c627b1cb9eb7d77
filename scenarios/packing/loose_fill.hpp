#pragma once
// The fast packing generator: random sequential addition of non-overlapping spheres into only the
// region that will be kept, at a loose packing fraction, from the floor up to the height that holds
// them all. Settling under gravity (by the scene) then compacts them to a dense packing in a few tau
// instead of the thesis's 238 tau pour and 112-322 tau settle (docs/physics/dem.md §6.3 #4).
#include "engine/particle_store.hpp"
#include "scenarios/packing/region.hpp"

#include <cstdint>
#include <vector>

namespace sfrdem::scenarios {

struct LooseFillSettings {
  FillRegion region;                // z_hi is ignored: the height follows from count and fraction
  std::uint64_t count = 0;
  double packing_fraction = 0.3;    // well below the random-sequential-addition limit of 0.38
  double diameter = 1.0;
  double density = 6.0 / M_PI;
  std::uint64_t seed = 1;
};

// Throws std::invalid_argument when the spheres cannot be placed (fraction too high for the region).
std::vector<ParticleState> loose_fill(const LooseFillSettings& settings);

}  // namespace sfrdem::scenarios
