#pragma once
// The `cost` block of every run's results (docs/results-folder.md), written in one place so that
// campaigns, the throughput estimate and the benchmarks read the same keys from every scene; and the
// `progress` of a run at its latest checkpoint, which the manifest holds while it is unfinished.
#include "engine/simulation.hpp"

#include <nlohmann/json.hpp>

namespace sfrdem::scenarios {

nlohmann::json run_cost(const Simulation& simulation, int threads);
// {"simulated_tau", "particle_steps"}: the simulated time and the particle-steps of the whole run so
// far, every resumption included (the engine's statistics travel in the checkpoint).
nlohmann::json run_progress(const Simulation& simulation);

}  // namespace sfrdem::scenarios
