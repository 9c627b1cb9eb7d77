#include "scenarios/scene_builder.hpp"

#include "engine/random.hpp"
#include "engine/time_step_rule.hpp"
#include "io/engine_config.hpp"
#include "io/lammps_files.hpp"
#include "scenarios/resource_check.hpp"

#include <array>
#include <cmath>
#include <filesystem>

#include <spdlog/spdlog.h>

namespace sfrdem::scenarios {

std::unique_ptr<Simulation> make_simulation(const io::Config& config, int threads) {
  auto simulation = std::make_unique<Simulation>(io::simulation_settings(config, threads));

  if (config.has("walls"))
    for (auto& wall : io::walls_from(config, "walls")) simulation->add_wall(std::move(wall));
  return simulation;
}

CollisionScales pair_collision_scales(const io::Config& config) {
  const SimulationSettings s = io::simulation_settings(config, 1);
  const double d = config.has("particles.diameter") ? config.number("particles.diameter") : 1.0;
  const double m = config.has("particles.density") ? config.number("particles.density") * M_PI / 6.0 * d * d * d : 1.0;
  return collision_scales(s.law, s.pair, 0.5 * m, 0.25 * d, 1.0);
}

void check_time_step(const io::Config& config) {
  const SimulationSettings s = io::simulation_settings(config, 1);
  // The dt rule of the stability map, for a pair of the scene's particles meeting at 1 d/tau.
  const TimeStepContext context{s.dt, s.law, pair_collision_scales(config), 1.0};
  const TimeStepAssessment assessment = assess_time_step(context);
  if (assessment.verdict == TimeStepVerdict::unstable && !config.boolean("time.allow_unstable_dt"))
    config.error("time.dt", assessment.message + " (set time.allow_unstable_dt to run anyway)");
  if (assessment.verdict != TimeStepVerdict::safe) spdlog::warn("{}", assessment.message);
}

io::Schema particle_source_schema() {
  using io::Range;
  io::Schema s;
  s.text("particles.source", "lattice", {"lattice", "lammps_data", "lammps_dump"},
         "where the initial particles come from");
  s.text("particles.file", "", {}, "LAMMPS data file (atom_style sphere) or text dump; relative to this JSON file");
  s.number_list("particles.frozen_types", std::vector<double>{}, "", Range::at_least(1),
                "LAMMPS atom types whose particles are frozen (for example a rough base)");
  s.vector3("particles.lattice.lo", std::array<double, 3>{0, 0, 0}, "d", "lower corner of the lattice region");
  s.vector3("particles.lattice.hi", std::array<double, 3>{10, 10, 10}, "d", "upper corner of the lattice region");
  s.number("particles.lattice.spacing", 1.05, "d", Range::positive(), "simple cubic lattice spacing");
  s.number("particles.lattice.jitter", 0.0, "d", Range::non_negative(),
           "random displacement of each site, at most this in each direction");
  s.number("particles.lattice.speed", 0.0, "d/tau", Range::non_negative(),
           "random initial velocity components, uniform in [-speed, speed]");
  s.integer("particles.lattice.frozen_layers", 0, Range::at_least(0),
            "the lowest layers of sites (along z) hold frozen particles, at rest: a rough base such as a chute's");
  s.number("particles.diameter", 1.0, "d", Range::positive(), "lattice particles: diameter");
  s.number("particles.density", 6.0 / M_PI, "m/d^3", Range::positive(),
           "lattice particles: solid density (6/pi gives m = 1 for d = 1)");
  s.integer("particles.seed", 1, Range::at_least(0), "random seed of the jitter and the velocities");
  return s;
}

std::string path_relative_to(const std::string& json_file, const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(json_file).parent_path() / path).string();
}

void add_particles(const io::Config& config, Simulation& simulation) {
  const std::string source = config.text("particles.source");
  auto& store = simulation.particles();
  if (source == "lattice") {
    const Vec3 lo = config.vector3("particles.lattice.lo"), hi = config.vector3("particles.lattice.hi");
    const double a = config.number("particles.lattice.spacing");
    const double d = config.number("particles.diameter");
    const double jitter = config.number("particles.lattice.jitter");
    const double speed = config.number("particles.lattice.speed");
    const auto frozen_layers = static_cast<std::uint64_t>(config.integer("particles.lattice.frozen_layers"));
    if (a < d + 2.0 * jitter)
      config.error("particles.lattice.spacing", "must be at least diameter + 2 jitter so that no particles overlap");
    // Sites per axis, counted before anything is allocated; the loops count in integers, so that a
    // far-off region (where adding the spacing would not move the coordinate) still ends.
    std::array<std::uint64_t, 3> n{};
    double sites = 1;
    for (int axis = 0; axis < 3; ++axis) {
      if (!(hi[axis] - lo[axis] >= d)) config.error("particles.lattice.hi", "the lattice region holds no particle");
      const double along = std::floor((hi[axis] - lo[axis] - d) / a + 1e-12) + 1.0;
      sites *= along;
      n[axis] = along < 1e18 ? static_cast<std::uint64_t>(along) : 0;
    }
    check_particles_fit(config, "particles.lattice", sites);
    Random random(static_cast<std::uint64_t>(config.integer("particles.seed")));
    const double mass = config.number("particles.density") * M_PI / 6.0 * d * d * d;
    std::uint64_t id = 1;
    for (std::uint64_t iz = 0; iz < n[2]; ++iz)
      for (std::uint64_t iy = 0; iy < n[1]; ++iy)
        for (std::uint64_t ix = 0; ix < n[0]; ++ix) {
          const double x = lo.x() + 0.5 * d + static_cast<double>(ix) * a;
          const double y = lo.y() + 0.5 * d + static_cast<double>(iy) * a;
          const double z = lo.z() + 0.5 * d + static_cast<double>(iz) * a;
          ParticleState p;
          p.id = id++;
          p.x = Vec3(x, y, z);
          if (jitter > 0)
            for (int k = 0; k < 3; ++k) p.x[k] += random.uniform(-jitter, jitter);
          if (speed > 0)
            for (int k = 0; k < 3; ++k) p.v[k] = random.uniform(-speed, speed);
          if (iz < frozen_layers) {  // drawn as the others, so the mobile sites do not depend on it
            p.group = Group::frozen;
            p.v.setZero();
          }
          p.radius = 0.5 * d;
          p.mass = mass;
          store.add(p);
        }
    return;
  }
  const std::string file = path_relative_to(config.file(), config.text("particles.file"));
  if (file.empty()) config.error("particles.file", "is required when particles.source is " + source);
  io::LammpsParticles loaded;
  try {
    loaded = source == "lammps_data" ? io::read_lammps_data(file) : io::read_lammps_dump(file);
  } catch (const std::runtime_error& e) {
    config.error("particles.file", e.what());
  }
  const auto frozen = config.numbers("particles.frozen_types");
  store.reserve(loaded.particles.size());
  for (std::size_t k = 0; k < loaded.particles.size(); ++k) {
    ParticleState p = loaded.particles[k];
    for (double t : frozen)
      if (static_cast<int>(t) == loaded.type[k]) {
        p.group = Group::frozen;
        p.v.setZero();
        p.omega.setZero();
      }
    store.add(p);
  }
}

}  // namespace sfrdem::scenarios
