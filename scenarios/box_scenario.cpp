// The generic scene: a box with optional walls and periodic axes, gravity, one contact law, particles
// from a lattice or a LAMMPS file, run for a number of steps. It also reproduces LAMMPS's chute
// benchmark (bench/in.chute) from that benchmark's data file.
#include "engine/simulation.hpp"
#include "io/atomic_file.hpp"
#include "io/engine_config.hpp"
#include "io/growing_csv.hpp"
#include "io/lammps_files.hpp"
#include "scenarios/progress.hpp"
#include "scenarios/run/run_cost.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/scene_builder.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace sfrdem::scenarios {

namespace {

io::Schema box_schema() {
  using io::Range;
  io::Schema s = io::engine_schema();
  s.include(particle_source_schema());
  s.object_list("walls", io::wall_variants(), "walls: planes (optionally with a slot or circular hole) and cylinders");
  s.vector3("box.lo", std::array<double, 3>{0, 0, 0}, "d", "lower corner of the box (periodic axes wrap here)");
  s.vector3("box.hi", std::array<double, 3>{10, 10, 10}, "d", "upper corner of the box");
  s.flags3("box.periodic", {false, false, false}, "periodic axes x, y, z");
  s.integer("run.steps", 1000, Range::at_least(0), "number of time steps");
  s.integer("output.thermo_every", 100, Range::at_least(1), "steps between rows of thermo.csv");
  s.integer("output.dump_every", 0, Range::at_least(0), "steps between LAMMPS text dumps in dump/ (0: none)");
  return s;
}

class BoxScenario : public Scenario {
 public:
  explicit BoxScenario(const io::Config& config) : config_(config) {
    check_time_step(config);
    const Vec3 lo = config.vector3("box.lo"), hi = config.vector3("box.hi");
    for (int a = 0; a < 3; ++a)
      if (!(hi[a] > lo[a])) config.error("box.hi", "must exceed box.lo on every axis");
    // The whole scene is built once here, so that everything its particles and walls can get wrong
    // is found before a results folder exists (the run builds it again with its own thread count).
    build(1);
  }

  void run(const RunOptions& options, io::Manifest& manifest) override {
    namespace fs = std::filesystem;
    auto simulation = build(options.threads);
    const auto periodic = config_.flags3("box.periodic");
    const Vec3 lo = config_.vector3("box.lo"), hi = config_.vector3("box.hi");
    spdlog::info("box: {} particles, {} walls, {} law, dt = {} tau; {}", simulation->particles().size(),
                 simulation->walls().size(), law_name(simulation->settings().law), simulation->dt(),
                 describe_time_step(simulation->time_step_context()));

    const auto steps = static_cast<std::uint64_t>(config_.integer("run.steps"));
    const auto thermo_every = static_cast<std::uint64_t>(config_.integer("output.thermo_every"));
    const auto dump_every = static_cast<std::uint64_t>(config_.integer("output.dump_every"));
    const fs::path out(options.output_dir);
    if (dump_every) fs::create_directories(out / "dump");
    io::GrowingCsv thermo({"step", "time", "kinetic_energy", "touching_pairs", "wall_contacts", "rebuilds", "max_overlap"});
    thermo.open((out / "thermo.csv").string());
    auto record = [&] {
      const auto& s = simulation->statistics();
      thermo.add_row({static_cast<double>(simulation->step_count()), simulation->time(), simulation->kinetic_energy(),
                      static_cast<double>(s.touching_pairs), static_cast<double>(s.wall_contacts),
                      static_cast<double>(s.rebuilds), simulation->last_health().max_overlap_fraction});
    };
    auto dump = [&] {
      const auto name = (out / "dump" / fmt::format("dump.{:09d}.lammpstrj", simulation->step_count())).string();
      io::write_atomically(name, [&](std::ostream& o) {
        io::write_lammps_dump(o, {static_cast<long long>(simulation->step_count()), lo, hi, periodic},
                              simulation->particles());
      });
    };
    record();
    if (dump_every) dump();
    Progress progress("box", static_cast<double>(steps) * simulation->dt());
    // run() to the next record, dump or progress report: faster than step by step.
    constexpr std::uint64_t kProgressSteps = 100;
    for (std::uint64_t k = 0; k < steps;) {
      std::uint64_t next = std::min({steps, k + kProgressSteps, (k / thermo_every + 1) * thermo_every});
      if (dump_every) next = std::min(next, (k / dump_every + 1) * dump_every);
      simulation->run(next - k);
      k = next;
      if (k % thermo_every == 0 || k == steps) record();
      if (dump_every && (k % dump_every == 0)) dump();
      progress.update(simulation->time(), simulation->statistics().particle_steps);
    }
    progress.finish(simulation->time(), simulation->statistics().particle_steps);

    const auto& s = simulation->statistics();
    const double n = static_cast<double>(simulation->particles().size());
    manifest.data()["results"] = {{"particles", simulation->particles().size()},
                                  {"simulated_tau", simulation->time()},
                                  {"final_kinetic_energy", simulation->kinetic_energy()},
                                  {"cost", run_cost(*simulation, options.threads)}};
    spdlog::info("box: {} steps, {:.2f} M particle-steps/s, {} rebuilds, {:.2f} contacts per particle",
                 s.steps, s.particle_steps_per_second() / 1e6, s.rebuilds, n > 0 ? 2.0 * s.touching_pairs / n : 0.0);
  }

 private:
  std::unique_ptr<Simulation> build(int threads) const {
    auto simulation = make_simulation(config_, threads);
    add_particles(config_, *simulation);
    simulation->boundaries().set_periodic_box(config_.vector3("box.lo"), config_.vector3("box.hi"),
                                              config_.flags3("box.periodic"));
    try {
      simulation->initialise();
    } catch (const std::invalid_argument& e) {
      config_.error("box", e.what());
    }
    return simulation;
  }

  io::Config config_;
};

const ScenarioRegistration registration{{
    "box",
    "a box with optional walls and periodic axes, gravity and particles from a lattice or a LAMMPS file",
    box_schema,
    [](const io::Config& config) { return std::make_unique<BoxScenario>(config); },
    [](const io::Config& config) {
      // Lattice sites, or the file's particles counted by reading it.
      double n = 0;
      if (config.text("particles.source") == "lattice") {
        const Vec3 extent = config.vector3("particles.lattice.hi") - config.vector3("particles.lattice.lo");
        const double a = config.number("particles.lattice.spacing");
        n = std::floor(extent.x() / a) * std::floor(extent.y() / a) * std::floor(extent.z() / a);
      } else {
        Simulation probe(io::simulation_settings(config, 1));
        add_particles(config, probe);
        n = static_cast<double>(probe.particles().size());
      }
      return n * static_cast<double>(config.integer("run.steps"));
    },
    {},
}};

}  // namespace

}  // namespace sfrdem::scenarios
