// The generic scene: a box with optional walls (planes with holes, cylinders, any of them moving) and
// periodic axes, gravity, one contact law, particles from a lattice or a LAMMPS file, run for a number
// of steps or of tau, with checkpoints, --resume and --stop-at as every scene. It reproduces LAMMPS's
// chute benchmark (bench/in.chute) from that benchmark's data file, and a rotating drum from JSON alone
// (examples/drum-small.json).
#include "engine/simulation.hpp"
#include "io/atomic_file.hpp"
#include "io/engine_config.hpp"
#include "io/growing_csv.hpp"
#include "io/lammps_files.hpp"
#include "scenarios/run/interrupt.hpp"
#include "scenarios/run/run_cost.hpp"
#include "scenarios/run/scene_run.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/scene_builder.hpp"
#include "scenarios/state_fields.hpp"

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
  s.nullable_number("run.steps", "", Range::non_negative(), "number of time steps (or give run.duration; neither: 1000)");
  s.nullable_number("run.duration", "tau", Range::non_negative(), "simulated time to run, instead of run.steps");
  s.number("output.checkpoint_every", 20.0, "tau", Range::non_negative(),
           "checkpoints (also written on SIGINT/SIGTERM, and at the end); 0: only then");
  s.integer("output.thermo_every", 100, Range::at_least(1), "steps between rows of thermo.csv");
  s.integer("output.dump_every", 0, Range::at_least(0), "steps between LAMMPS text dumps in dump/ (0: none)");
  return s;
}

// The run's length in steps: run.steps, or run.duration in whole steps, or 1,000 when neither is given.
std::uint64_t run_steps(const io::Config& config) {
  const bool by_steps = !config.is_null("run.steps"), by_time = !config.is_null("run.duration");
  if (by_steps && by_time) config.error("run.duration", "give run.steps or run.duration, not both");
  if (by_time) return static_cast<std::uint64_t>(std::llround(config.number("run.duration") / config.number("time.dt")));
  if (!by_steps) return 1000;
  const double steps = config.number("run.steps");
  if (steps != std::floor(steps) || !(steps < 1e15)) config.error("run.steps", "must be a whole number of steps below 1e15");
  return static_cast<std::uint64_t>(steps);
}

class BoxScenario : public Scenario {
 public:
  explicit BoxScenario(const io::Config& config) : config_(config) {
    check_time_step(config);
    const Vec3 lo = config.vector3("box.lo"), hi = config.vector3("box.hi");
    for (int a = 0; a < 3; ++a)
      if (!(hi[a] > lo[a])) config.error("box.hi", "must exceed box.lo on every axis");
    run_steps(config);
    // The whole scene is built once here, so that everything its particles and walls can get wrong
    // is found before a results folder exists (the run builds it again with its own thread count).
    build(1);
  }

  void run(const RunOptions& options, io::Manifest& manifest) override {
    namespace fs = std::filesystem;
    auto simulation = build(options.threads);
    Simulation& sim = *simulation;
    const auto periodic = config_.flags3("box.periodic");
    const Vec3 lo = config_.vector3("box.lo"), hi = config_.vector3("box.hi");
    const std::uint64_t steps = run_steps(config_);
    const auto thermo_every = static_cast<std::uint64_t>(config_.integer("output.thermo_every"));
    const auto dump_every = static_cast<std::uint64_t>(config_.integer("output.dump_every"));
    const fs::path out(options.output_dir);
    if (dump_every) fs::create_directories(out / "dump");
    auto record = [&] {
      const auto& s = sim.statistics();
      thermo_.add_row({static_cast<double>(sim.step_count()), sim.time(), sim.kinetic_energy(),
                       static_cast<double>(s.touching_pairs), static_cast<double>(s.wall_contacts),
                       static_cast<double>(s.rebuilds), sim.last_health().max_overlap_fraction});
    };
    auto dump = [&] {
      const auto name = (out / "dump" / fmt::format("dump.{:09d}.lammpstrj", sim.step_count())).string();
      io::write_atomically(name, [&](std::ostream& o) {
        io::write_lammps_dump(o, {static_cast<long long>(sim.step_count()), lo, hi, periodic}, sim.particles());
      });
    };
    // Everything the box does between steps happens at multiples of its intervals in steps, so its
    // only state is the thermo table.
    auto save = [this](std::ostream& o) {
      SceneFieldsOut fields{o};
      fields.object(thermo_.table());
    };
    InterruptGuard guard;
    SceneRun run(sim, options.output_dir, config_.json(), config_.number("output.checkpoint_every"), save, options.stop_at);
    run.after_each_checkpoint(progress_recorder(sim, manifest, "box"));
    if (options.resume) {
      SceneRun::restore(options.output_dir, sim, [this](std::istream& in) {
        SceneFieldsIn fields(in, "checkpoint (box)");
        fields.object(thermo_.table());
      }, config_.json());
      spdlog::info("box: resumed at step {} (t = {:.3f} tau)", sim.step_count(), sim.time());
    }
    thermo_.open((out / "thermo.csv").string());
    spdlog::info("box: {} particles, {} walls, {} law, dt = {} tau; {}", sim.particles().size(), sim.walls().size(),
                 law_name(sim.settings().law), sim.dt(), describe_time_step(sim.time_step_context()));
    if (sim.step_count() == 0) {
      record();
      if (dump_every) dump();
    }
    // The steps up to the next thermo row or dump run as one Simulation::run(), which gives the same
    // bits as stepping one by one, faster.
    auto next_due = [&] {
      const std::uint64_t k = sim.step_count();
      std::uint64_t next = std::min(steps, (k / thermo_every + 1) * thermo_every);
      if (dump_every) next = std::min(next, (k / dump_every + 1) * dump_every);
      return next - k;  // at least 1: advance() steps only while k < steps
    };
    run.advance("box", static_cast<double>(steps) * sim.dt(), [&] {
      const std::uint64_t k = sim.step_count();
      if (k % thermo_every == 0 || k == steps) record();
      if (dump_every && k % dump_every == 0) dump();
    }, {}, next_due);
    run.checkpoint();

    const auto& s = sim.statistics();
    const double n = static_cast<double>(sim.particles().size());
    manifest.data()["results"] = {{"particles", sim.particles().size()},
                                  {"steps", sim.step_count()},
                                  {"simulated_tau", sim.time()},
                                  {"final_kinetic_energy", sim.kinetic_energy()},
                                  {"cost", run_cost(sim, options.threads)}};
    spdlog::info("box: {} steps, {:.2f} M particle-steps/s, {} rebuilds, {:.2f} contacts per particle", s.steps,
                 s.particle_steps_per_second() / 1e6, s.rebuilds, n > 0 ? 2.0 * s.touching_pairs / n : 0.0);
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
  io::GrowingCsv thermo_{{"step", "time", "kinetic_energy", "touching_pairs", "wall_contacts", "rebuilds", "max_overlap"}};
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
      return n * static_cast<double>(run_steps(config));
    },
    {},
}};

}  // namespace

}  // namespace sfrdem::scenarios
