#pragma once
// What a packing is: its bulk packing fraction and the height of its top surface, from the vertical
// profile of solid fraction in slabs one diameter thick over the floor it covers (FillRegion::occupied_by).
#include "engine/particle_store.hpp"

namespace sfrdem::scenarios {

struct PackingStats {
  std::size_t particles = 0;
  double bed_height = 0.0;        // where the slab fraction falls below half the bulk value
  double bulk_fraction = 0.0;     // mean slab fraction between 20 % and 80 % of the bed height
  double mean_fraction = 0.0;     // all particles over base area x bed height
  double kinetic_energy_per_particle = 0.0;
};

// `base_area` is the horizontal area the packing covers; only mobile particles above z_floor count.
PackingStats packing_stats(const ParticleStore& particles, double base_area, double z_floor = 0.0);

}  // namespace sfrdem::scenarios
