#include "scenarios/run/run_cost.hpp"

#include "engine/parallel.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace sfrdem::scenarios {

nlohmann::json run_cost(const Simulation& simulation, int threads) {
  const RunStatistics& s = simulation.statistics();
  const double n = std::max<double>(1.0, static_cast<double>(simulation.particles().size()));
  return {{"steps", s.steps},
          {"particle_steps", s.particle_steps},
          {"wall_seconds", s.wall_seconds},
          {"cpu_seconds", s.cpu_seconds},
          {"particle_steps_per_second", s.particle_steps_per_second()},
          {"neighbor_rebuilds", s.rebuilds},
          {"bytes_per_particle", simulation.bytes_per_particle()},
          {"contacts_per_particle", 2.0 * s.touching_pairs / n},
          {"listed_pairs_per_particle", s.listed_pairs / n},
          {"wall_contacts", s.wall_contacts},
          {"rebuild_seconds", s.rebuild_seconds},
          {"integrate_seconds", s.integrate_seconds},
          {"force_seconds", s.force_seconds},
          {"threads", threads},
          {"thread_runtime", thread_runtime_name(simulation.settings().runtime)}};
}

nlohmann::json run_progress(const Simulation& simulation) {
  return {{"simulated_tau", simulation.time()}, {"particle_steps", simulation.statistics().particle_steps}};
}

std::function<void()> progress_recorder(const Simulation& simulation, io::Manifest& manifest, std::string scene) {
  return [&simulation, &manifest, scene = std::move(scene)] {
    try {
      manifest.data()["progress"] = run_progress(simulation);
      manifest.write();
    } catch (const std::exception& e) {
      spdlog::warn("{}: the checkpoint's progress is not in manifest.json: {}", scene, e.what());
    }
  };
}

}  // namespace sfrdem::scenarios
