#pragma once
// The `cost` block of every run's results (docs/results-folder.md), written in one place so that
// campaigns, the throughput estimate and the benchmarks read the same keys from every scene.
#include "engine/simulation.hpp"

#include <nlohmann/json.hpp>

namespace sfrdem::scenarios {

nlohmann::json run_cost(const Simulation& simulation, int threads);

}  // namespace sfrdem::scenarios
