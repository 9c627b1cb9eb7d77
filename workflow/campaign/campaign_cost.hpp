#pragma once
// The cost of a campaign before it runs: each case's particle-steps left to run (the scene's own
// estimate, less what a case to resume has done), the total, and the time at a measured throughput
// with N cases at once, a case that starts from another's packing waiting for it.
#include "workflow/campaign/campaign_expansion.hpp"
#include "workflow/campaign/throughput_calibration.hpp"
#include "scenarios/report_text.hpp"

#include <string>
#include <vector>

namespace sfrdem::workflow::campaign {

struct CostEstimate {
  std::vector<double> case_particle_steps;  // what is left of each case to run; 0 for the others
  std::vector<double> case_seconds;         // one per case; 0 for those not to run
  double particle_steps = 0.0;       // total of the cases to run
  double seconds = 0.0;              // wall time of the whole schedule
  int cases_to_run = 0;
};

// `to_run[k]`: whether case k still has to run (finished cases cost nothing); `done[k]` (empty: none)
// the particle-steps a case to resume has behind it, which its estimate is priced without.
CostEstimate estimate_cost(const Campaign& campaign, const std::vector<bool>& to_run, const Throughput& throughput,
                           int jobs, const std::vector<double>& done = {});

// The plan as printed before anything runs: one line per case (state, particle-steps left, time,
// particles, memory budget, packing, parameters), then the totals and how the throughput was
// measured. jobs = 0: a Slurm array, all at once.
std::string describe_plan(const Campaign& campaign, const std::vector<std::string>& states, const CostEstimate& cost,
                          const Throughput& throughput, int jobs, int threads);

}  // namespace sfrdem::workflow::campaign
