// The cost printed before a campaign runs: the scene's particle-steps per case, a schedule in which a
// case that reuses a packing waits for the case making it, a calibrated throughput, and a dry run that
// prints all of it and writes nothing.
#include "expand_campaign.hpp"
#include "program_support.hpp"
#include "scene_fixtures.hpp"

#include "workflow/campaign/campaign_cost.hpp"
#include "workflow/campaign/campaign_expansion.hpp"
#include "workflow/campaign/throughput_calibration.hpp"
#include "scenarios/usable_cores.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace sfrdem::testing {
namespace {

using namespace workflow::campaign;
using nlohmann::json;
using nlohmann::ordered_json;

TEST(CampaignCost, CasesReusingAPackingWaitForItsMaker) {
  // Two frictions (two packings), each with two shear rates (the second reuses the first's packing).
  const auto c = expand_with_base(tiny_couette(), R"({"vary": {"contact.mu": [0.1, 0.3], "shear.angular_velocity": [0.05, 0.1]}})");
  const Throughput rate{1e6, "given"};
  const std::vector<bool> all(4, true);
  const auto one = estimate_cost(c, all, rate, 1);
  double total = 0;
  for (const auto& k : c.cases) total += k.particle_steps;
  EXPECT_DOUBLE_EQ(one.particle_steps, total);
  EXPECT_NEAR(one.seconds, total / 1e6, 1e-9 * total);
  EXPECT_EQ(one.cases_to_run, 4);
  // Two at a time: both makers first, then both users.
  const auto two = estimate_cost(c, all, rate, 2);
  EXPECT_NEAR(two.seconds, (c.cases[0].particle_steps + c.cases[1].particle_steps) / 1e6, 1e-6);
  // Everything at once cannot beat a maker followed by its user.
  const auto many = estimate_cost(c, all, rate, 100);
  EXPECT_NEAR(many.seconds, two.seconds, 1e-6);
  // Finished cases cost nothing.
  const auto rest = estimate_cost(c, {false, true, false, true}, rate, 1);
  EXPECT_EQ(rest.cases_to_run, 2);
  EXPECT_NEAR(rest.seconds, (c.cases[1].particle_steps + c.cases[3].particle_steps) / 1e6, 1e-6);
  EXPECT_EQ(rest.case_seconds[0], 0.0);
  // A case resumed a quarter of the way costs three quarters; one further on than its estimate
  // (an estimate is not a measurement) costs nothing more, and still counts as a case to run.
  const double quarter = 0.25 * c.cases[1].particle_steps;
  const auto resumed = estimate_cost(c, {false, true, false, true}, rate, 1, {0.0, quarter, 0.0, 2.0 * c.cases[3].particle_steps});
  EXPECT_EQ(resumed.cases_to_run, 2);
  EXPECT_DOUBLE_EQ(resumed.case_particle_steps[1], c.cases[1].particle_steps - quarter);
  EXPECT_EQ(resumed.case_particle_steps[3], 0.0);
  EXPECT_DOUBLE_EQ(resumed.particle_steps, c.cases[1].particle_steps - quarter);
  EXPECT_NEAR(resumed.seconds, (c.cases[1].particle_steps - quarter) / 1e6, 1e-6);
}

TEST(CampaignCost, CalibrationMeasuresAPositiveThroughputWithTheCampaignsLaw) {
  auto scene = scenarios::load_scene(tiny_couette(), "t.json").config.json();
  scene["contact"]["law"] = "hooke";
  const Throughput t = calibrate_throughput(scene, 1, 0.2);
  EXPECT_GT(t.particle_steps_per_second, 1e4);
  EXPECT_NE(t.how.find("3072 touching spheres"), std::string::npos) << t.how;
  EXPECT_NE(t.how.find("hooke"), std::string::npos) << t.how;
}

TEST(CampaignCost, DryRunPrintsThePlanAndWritesNothing) {
  const std::string dir = fresh_folder("campaign-dry-run");
  json campaign = json::parse(R"({"campaign": "dry", "vary": {"drain.friction": [0.2, 0.4]}})");
  campaign["base"] = quick_silo();
  const std::string file = write_json_file(dir, "dry.json", campaign);
  const auto r = run_sfrdem({"sweep", file, "--dry-run", "--out", dir + "/results", "--jobs", "2", "--throughput", "2e6"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* part : {"friction-0.2", "friction-0.4", "own, shared with 1", "from friction-0.2",
                           "1 packing for 2 cases", "estimated cost of the 2 cases to run", "2e+06 particle-steps/s",
                           "2 at a time", "dry run", "particles    memory",
                           // quick_silo's 150 particles at the budget of 1,000 bytes each
                           "memory: 0.15 MB for the largest case (150 particles"})
    EXPECT_NE(r.output.find(part), std::string::npos) << part << " in " << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/results"));
}

TEST(CampaignCost, ByDefaultCasesRunOnePerCoreOnOneThreadEachAndALoneCaseTakesEveryCore) {
  const int cores = scenarios::usable_cores();  // what the child sweep will see too
  const std::string dir = fresh_folder("campaign-default-jobs");
  const auto plan_of = [&](const char* vary) {
    json campaign = json::parse(std::string(R"({"campaign": "jobs", "vary": )") + vary + "}");
    campaign["base"] = quick_silo();
    const std::string file = write_json_file(dir, "jobs.json", campaign);
    const auto r = run_sfrdem({"sweep", file, "--dry-run", "--out", dir + "/results", "--throughput", "2e6"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output;
  };
  const auto at_a_time = [](int jobs, int threads) {
    return fmt::format("{} at a time with {} thread{} each", jobs, threads, threads == 1 ? "" : "s");
  };
  const int two = std::min(cores, 2);
  EXPECT_NE(plan_of(R"({"seed": [1, 2]})").find(at_a_time(two, std::max(1, cores / two))), std::string::npos);
  EXPECT_NE(plan_of(R"({"seed": [1]})").find(at_a_time(1, cores)), std::string::npos);
}

}  // namespace
}  // namespace sfrdem::testing
