#include "workflow/campaign/campaign_cost.hpp"

#include "workflow/campaign/case_naming.hpp"
#include "scenarios/resource_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>

namespace sfrdem::workflow::campaign {

namespace {
std::string memory_text(double bytes) {
  return bytes >= 1e9 ? fmt::format("{:.3g} GB", bytes / 1e9) : fmt::format("{:.3g} MB", bytes / 1e6);
}
}  // namespace

CostEstimate estimate_cost(const Campaign& campaign, const std::vector<bool>& to_run, const Throughput& throughput,
                           int jobs, const std::vector<double>& done_steps) {
  CostEstimate e;
  const std::size_t n = campaign.cases.size();
  std::map<std::string, std::size_t> index;
  for (std::size_t k = 0; k < n; ++k) index[campaign.cases[k].id] = k;
  e.case_particle_steps.assign(n, 0.0);
  e.case_seconds.assign(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    if (!to_run[k]) continue;
    ++e.cases_to_run;
    // The estimate is the scene's, not a measurement: a case further on than it says is priced at 0.
    const double done = k < done_steps.size() ? done_steps[k] : 0.0;
    const double left = std::max(campaign.cases[k].particle_steps - done, 0.0);
    e.case_particle_steps[k] = left;
    e.particle_steps += left;
    e.case_seconds[k] = throughput.particle_steps_per_second > 0 ? left / throughput.particle_steps_per_second : NAN;
  }
  // List scheduling in the campaign's order, as the sweep runs them: a free slot takes the first case
  // whose packing is ready.
  std::vector<bool> done(n, false), started(n, false);
  for (std::size_t k = 0; k < n; ++k) done[k] = !to_run[k];
  using Running = std::pair<double, std::size_t>;  // finish time, case
  std::priority_queue<Running, std::vector<Running>, std::greater<>> running;
  double now = 0.0;
  auto ready = [&](std::size_t k) {
    const auto& from = campaign.cases[k].packing_from;
    return !done[k] && !started[k] && (from.empty() || done[index[from]]);
  };
  while (true) {
    for (std::size_t k = 0; k < n && static_cast<int>(running.size()) < jobs; ++k)
      if (ready(k)) {
        started[k] = true;
        running.push({now + e.case_seconds[k], k});
      }
    if (running.empty()) break;
    const auto [t, k] = running.top();
    running.pop();
    now = t;
    done[k] = true;
  }
  e.seconds = now;
  return e;
}

std::string describe_plan(const Campaign& campaign, const std::vector<std::string>& states, const CostEstimate& cost,
                          const Throughput& throughput, int jobs, int threads) {
  std::size_t width = 4;
  for (const auto& c : campaign.cases) width = std::max(width, c.id.size());
  std::string out = fmt::format("campaign '{}' ({} scene): {} case{}{}\n", campaign.spec.name, campaign.type->name,
                                campaign.cases.size(), campaign.cases.size() == 1 ? "" : "s",
                                campaign.spec.description.empty() ? "" : ": " + campaign.spec.description);
  std::size_t state_width = 12;
  for (const auto& s : states) state_width = std::max(state_width, s.size());
  out += fmt::format("  {:<{}}  {:<{}}  {:>14}  {:>10}  {:>9}  {:>8}  {}\n", "case", width, "state", state_width,
                     "left to run", "time", "particles", "memory", "packing; parameters");
  for (std::size_t k = 0; k < campaign.cases.size(); ++k) {
    const auto& c = campaign.cases[k];
    const std::string parameters = describe_settings(c.settings);
    const std::string packing = !c.packing_from.empty() ? "from " + c.packing_from
                                : c.packing_users.empty() ? "own"
                                                          : fmt::format("own, shared with {}", c.packing_users.size());
    const bool finished = states[k] == "finished";
    out += fmt::format("  {:<{}}  {:<{}}  {:>14}  {:>10}  {:>9}  {:>8}  {}; {}\n", c.id, width, states[k], state_width,
                       finished ? std::string("-") : fmt::format("{:.3g}", cost.case_particle_steps[k]),
                       finished ? "-" : scenarios::human_duration(cost.case_seconds[k]),
                       std::isnan(c.particles) ? std::string("?") : fmt::format("{:.3g}", c.particles),
                       std::isnan(c.particles) ? std::string("?") : memory_text(c.particles * scenarios::kPlannedBytesPerParticle),
                       packing, parameters.empty() ? "(the base scene)" : parameters);
  }
  std::size_t packings = 0;
  for (const auto& c : campaign.cases) packings += c.packing_from.empty() ? 1 : 0;
  out += fmt::format("  {} packing{} for {} case{}\n", packings, packings == 1 ? "" : "s", campaign.cases.size(),
                     campaign.cases.size() == 1 ? "" : "s");
  double largest = 0.0;
  for (const auto& c : campaign.cases)
    if (!std::isnan(c.particles)) largest = std::max(largest, c.particles);
  if (largest > 0)
    out += fmt::format("  memory: {} for the largest case ({:.3g} particles at the {:.0f} bytes each budgeted), times "
                       "the cases run at once\n",
                       memory_text(largest * scenarios::kPlannedBytesPerParticle), largest,
                       scenarios::kPlannedBytesPerParticle);
  out += fmt::format("estimated cost of the {} case{} to run: {:.3g} particle-steps", cost.cases_to_run,
                     cost.cases_to_run == 1 ? "" : "s", cost.particle_steps);
  if (throughput.particle_steps_per_second > 0)
    out += fmt::format("; at {:.3g} particle-steps/s per case ({}), {} with {} thread{} each: about {}",
                       throughput.particle_steps_per_second, throughput.how,
                       jobs > 0 ? fmt::format("{} at a time", jobs) : std::string("as a job array, every case at once"),
                       threads, threads == 1 ? "" : "s", scenarios::human_duration(cost.seconds));
  return out + "\n";
}

}  // namespace sfrdem::workflow::campaign
