#pragma once
// How fast this machine steps the campaign's particles, for the cost estimate: a short run of a dense
// box of touching spheres with the campaign's contact law, time step and neighbour settings, at the
// thread count each case will get; or, better, what finished cases of the campaign measured.
#include "workflow/campaign/campaign_folder.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace sfrdem::workflow::campaign {

struct Throughput {
  double particle_steps_per_second = 0.0;  // per case (one job), at its thread count
  std::string how;                         // one line: how it was measured
};

// Runs about `seconds` of a 16 x 16 x 12 simple-cubic box of touching spheres (3,072) on a floor,
// periodic in x and y, with small random velocities, using `scene`'s contact.*, time.*, neighbor.* and
// parallel.* keys.
Throughput calibrate_throughput(const nlohmann::json& scene, int threads, double seconds = 2.0);

// The median particle-steps/s of the campaign's finished cases that ran with `threads` threads;
// nothing (zero) when there are none.
Throughput measured_by_finished_cases(const Campaign& campaign, const CampaignLayout& layout, int threads);

}  // namespace sfrdem::workflow::campaign
