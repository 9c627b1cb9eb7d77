#pragma once
// The stability map (issue: "test stability where methods fail"): for each integrator and contact
// law, the time step is swept up to and past failure on three small problems: a two-body collision,
// a packing at rest under gravity and a sheared flow down a rough incline. Each run reports its
// energy error and largest overlap, or how the health check stopped it.
#include "engine/simulation.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sfrdem::workflow {

enum class StabilityTest { collision, packing_at_rest, sheared_flow };
const char* stability_test_name(StabilityTest test);

struct StabilityPoint {
  Integrator integrator;
  ContactLawKind law;
  StabilityTest test;
  double dt_over_tc;       // dt / t_c, t_c of a pair collision at 1 d/tau
  double energy_error;     // collision: |1 - E_after/E_before| undamped; others: relative to the finest step
  double max_overlap;      // largest overlap seen, in diameters
  bool failed;             // stopped by the health check, or the result is unphysical
  std::string diagnosis;   // the health check's message when it stopped the run
};

struct StabilitySettings {
  std::vector<double> dt_over_tc{0.005, 0.01, 0.02, 0.04, 0.07, 0.1, 0.15, 0.2, 0.3, 0.45, 0.7, 1.0, 1.5};
  int threads = 1;
};

std::vector<StabilityPoint> stability_map(const StabilitySettings& settings);

// The dt rule read off a map: per method, the largest dt/t_c up to which every test stayed accurate
// (collision and flow energies within 1 %, the packing no less at rest than at the finest step, overlaps
// within 10 % of the finest step's) and the smallest at which one failed.
nlohmann::json dt_rule_from_map(const std::vector<StabilityPoint>& points);

}  // namespace sfrdem::workflow
