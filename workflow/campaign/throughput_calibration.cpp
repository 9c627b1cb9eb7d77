#include "workflow/campaign/throughput_calibration.hpp"

#include "io/engine_config.hpp"
#include "io/results_folder.hpp"
#include "io/schema.hpp"
#include "scenarios/scene_builder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <vector>

namespace sfrdem::workflow::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

Throughput calibrate_throughput(const json& scene, int threads, double seconds) {
  // Read with the engine's keys alone, not as a box scene: no code outside a scene's folder names a
  // scene (docs/architecture.md), and the calibration needs nothing a scene adds.
  io::Schema schema = io::engine_schema();
  schema.include(scenarios::particle_source_schema());
  schema.object_list("walls", io::wall_variants(), "the floor");
  json input = {{"particles",
                 {{"source", "lattice"},
                  {"lattice", {{"lo", {0, 0, 0}}, {"hi", {16, 16, 12}}, {"spacing", 1.0}, {"speed", 0.05}}}}}};
  for (const char* section : {"contact", "time", "neighbor", "parallel"})
    if (scene.contains(section)) input[section] = scene[section];
  const double mu = scene.contains("contact") ? scene["contact"].value("mu", 0.5) : 0.5;
  input["walls"] = json::array({{{"type", "plane"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"mu", mu}}});
  const std::string name = "<throughput calibration>";
  const io::Config config(schema.resolve(input, name), name);
  auto sim = scenarios::make_simulation(config, threads);
  scenarios::add_particles(config, *sim);
  sim->boundaries().set_periodic_box(Vec3(0, 0, 0), Vec3(16, 16, 40), {true, true, false});
  sim->initialise();
  for (int k = 0; k < 100; ++k) sim->step();  // first lists, first contacts
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const auto steps0 = sim->statistics().particle_steps;
  double elapsed = 0.0;
  while (elapsed < seconds) {
    for (int k = 0; k < 50; ++k) sim->step();
    elapsed = std::chrono::duration<double>(clock::now() - start).count();
  }
  const double rate = static_cast<double>(sim->statistics().particle_steps - steps0) / elapsed;
  const std::string law = config.text("contact.law");
  return {rate, fmt::format("calibrated: {:.1f} s of a box of {} touching spheres ({} law, dt = {} tau) on {} thread{}",
                            elapsed, sim->particles().size(), law, config.number("time.dt"), threads,
                            threads == 1 ? "" : "s")};
}

Throughput measured_by_finished_cases(const Campaign& campaign, const CampaignLayout& layout, int threads) {
  std::vector<double> rates;
  for (const auto& c : campaign.cases) {
    const std::string dir = layout.case_dir(c.id);
    if (!fs::exists(fs::path(dir) / "manifest.json")) continue;
    try {
      const json m = io::Manifest::read(dir);
      if (m.value("status", "") != "finished") continue;
      const json cost = m["results"].value("cost", json::object());
      if (cost.value("threads", 0) != threads) continue;
      const double rate = cost.value("particle_steps_per_second", 0.0);
      if (rate > 0.0) rates.push_back(rate);
    } catch (const std::exception&) {
      continue;  // an unreadable manifest says nothing about speed
    }
  }
  if (rates.empty()) return {};
  std::sort(rates.begin(), rates.end());
  return {rates[rates.size() / 2], fmt::format("measured: median of {} finished case{} of this campaign on {} thread{}",
                                               rates.size(), rates.size() == 1 ? "" : "s", threads,
                                               threads == 1 ? "" : "s")};
}

}  // namespace sfrdem::workflow::campaign
