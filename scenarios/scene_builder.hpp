#pragma once
// Pieces every scene uses: a Simulation from the shared engine keys, and particles from a lattice or
// a LAMMPS file.
#include "engine/simulation.hpp"
#include "io/config.hpp"
#include "io/schema.hpp"

#include <memory>

namespace sfrdem::scenarios {

std::unique_ptr<Simulation> make_simulation(const io::Config& config, int threads);
// Collision time, restitution and critical step of two of the scene's particles meeting at 1 d/tau
// (the reference collision of the dt rule and of `dt_over_tc` in the speed-accuracy study).
CollisionScales pair_collision_scales(const io::Config& config);
// The stability map's dt rule: warns outside the accurate range, refuses (io::ConfigError on time.dt)
// beyond the failure line unless time.allow_unstable_dt. Scenes call it while validating their input.
void check_time_step(const io::Config& config);

// Keys particles.* : source (lattice | lammps_data | lammps_dump), file, frozen_types, lattice.* (its
// lowest frozen_layers frozen).
io::Schema particle_source_schema();
// Adds the particles the configuration describes. Paths are relative to the JSON file's folder.
void add_particles(const io::Config& config, Simulation& simulation);

// Resolves a path given in a JSON file relative to that file's folder.
std::string path_relative_to(const std::string& json_file, const std::string& path);

}  // namespace sfrdem::scenarios
