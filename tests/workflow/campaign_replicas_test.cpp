// Replicas in a campaign: cases that differ only by their seed are combined into one value per
// physical case, and the friction trend is fitted through the combined cases with its error. On
// synthetic cases (b = 1 + 0.1 mu_c, replicas scattering by their stated errors) the trend recovers
// its slope within its error at the stated rate.
#include "workflow/campaign/replica_groups.hpp"
#include "scenarios/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sfrdem::workflow::campaign {
namespace {

using nlohmann::json;

// The Couette scene's own observables, as its registration reports them.
const std::vector<scenarios::ReportedObservable>& couette_observables() {
  return scenarios::ScenarioRegistry::find("couette")->reporting.observables;
}

json synthetic_results(std::mt19937_64& rng, double error, int replicas) {
  std::normal_distribution<double> normal;
  json results = {{"cases", json::array()}};
  for (double mu : {0.1, 0.3, 0.5, 0.7, 0.9})
    for (int seed = 1; seed <= replicas; ++seed) {
      const double b = 1.0 + 0.1 * mu + error * normal(rng);
      results["cases"].push_back({{"id", "mu-" + std::to_string(mu) + "_seed-" + std::to_string(seed)},
                                  {"parameters", {{"contact.mu", mu}, {"seed", seed}}},
                                  {"status", "finished"},
                                  {"metrics", {{"half_width_dem", b}, {"half_width_dem_uncertainty", error}}}});
    }
  return results;
}

TEST(CampaignReplicas, CasesDifferingOnlyBySeedAreCombined) {
  std::mt19937_64 rng(1);
  json results = synthetic_results(rng, 0.01, 3);
  results["cases"][1]["status"] = "failed: physics failure";  // left out of its group's value
  const json groups = replica_groups(couette_observables(), results);
  ASSERT_EQ(groups.size(), 5u);
  EXPECT_EQ(groups[0]["parameters"], json({{"contact.mu", 0.1}}));
  EXPECT_EQ(groups[0]["cases"].size(), 3u);
  const json& first = groups[0]["observables"]["half_width"];
  EXPECT_EQ(first["replicas"], 2);
  const double mean = 0.5 * (results["cases"][0]["metrics"]["half_width_dem"].get<double>() +
                             results["cases"][2]["metrics"]["half_width_dem"].get<double>());
  EXPECT_NEAR(first["value"].get<double>(), mean, 1e-15);
  EXPECT_GE(first["uncertainty"].get<double>(), 0.01 / std::sqrt(2.0) - 1e-15);  // never below the runs' own
  EXPECT_TRUE(groups[0]["observables"]["near_wall_velocity"].is_null());       // not measured here
}

TEST(CampaignReplicas, TheFrictionTrendRecoversItsSlopeAtTheStatedRate) {
  // Three replicas of 1 % error per friction: combined errors 0.0058 d, the slope's error
  // 0.0058 / sqrt(sum (mu - 0.5)^2) = 0.0091 d. With honest errors the max(1, Birge) rules, for the
  // replicas (2 dof) and for the line (3 dof), only widen the interval: the slope is covered 0.746 of
  // the time (the same rules on 2e5 campaigns drawn with numpy). Tolerance: 3.5 binomial sigmas of
  // 1000 campaigns (0.048).
  std::mt19937_64 rng(2);
  int covered = 0;
  const int campaigns = 1000;
  for (int k = 0; k < campaigns; ++k) {
    const json t = trend(replica_groups(couette_observables(), synthetic_results(rng, 0.01, 3)), "contact.mu", "half_width");
    ASSERT_EQ(t["points"], 5);
    covered += std::abs(t["slope"].get<double>() - 0.1) < t["slope_uncertainty"].get<double>();
  }
  EXPECT_NEAR(covered, campaigns * 0.746, 3.5 * std::sqrt(campaigns * 0.746 * 0.254));
}

TEST(CampaignReplicas, ExactCasesGiveTheExactTrend) {
  std::mt19937_64 rng(3);
  const json t = trend(replica_groups(couette_observables(), synthetic_results(rng, 1e-12, 2)), "contact.mu", "half_width");
  EXPECT_NEAR(t["slope"].get<double>(), 0.1, 1e-9);
  EXPECT_NEAR(t["intercept"].get<double>(), 1.0, 1e-9);
  EXPECT_TRUE(trend(json::array(), "contact.mu", "half_width").is_null());
}

}  // namespace
}  // namespace sfrdem::workflow::campaign
