#pragma once
// The `cost` block of every run's results (docs/results-folder.md), written in one place so that
// campaigns, the throughput estimate and the benchmarks read the same keys from every scene; and the
// `progress` of a run at its latest checkpoint, which the manifest holds while it is unfinished.
#include "engine/simulation.hpp"
#include "io/results_folder.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>

namespace sfrdem::scenarios {

nlohmann::json run_cost(const Simulation& simulation, int threads);
// {"simulated_tau", "particle_steps"}: the simulated time and the particle-steps of the whole run so
// far, every resumption included (the engine's statistics travel in the checkpoint).
nlohmann::json run_progress(const Simulation& simulation);
// For SceneRun::after_each_checkpoint: writes run_progress into the manifest. A convenience for
// plans, so a manifest that cannot be written then is only warned about (naming `scene`): it must
// not fail a run whose checkpoint was written (the manifest is written again at the end, where a
// failure does count).
std::function<void()> progress_recorder(const Simulation& simulation, io::Manifest& manifest, std::string scene);

}  // namespace sfrdem::scenarios
