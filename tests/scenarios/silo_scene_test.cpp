// The silo scene end to end on a tiny silo: particle bookkeeping, a steady positive outflow, and a
// downward-velocity profile peaked over the orifice.
#include "scene_fixtures.hpp"
#include "scene_runner.hpp"

#include <gtest/gtest.h>

namespace sfrdem::testing {
namespace {

class TinySilo : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { outcome_ = new SceneOutcome(run_scene(tiny_silo(), fresh_folder("tiny-silo"))); }
  static void TearDownTestSuite() { delete outcome_; }
  static SceneOutcome* outcome_;
};
SceneOutcome* TinySilo::outcome_ = nullptr;

TEST_F(TinySilo, ParticlesInsidePlusRemovedEqualTheInitialCountAtAllTimes) {
  const auto rows = read_csv(outcome_->dir + "/thermo.csv");  // time, particles, ke, touching, overlap, removed, ...
  ASSERT_GT(rows.size(), 20u);
  double drained = 0;
  for (const auto& r : rows) {
    if (r[1] == 0) continue;  // before the packing existed
    EXPECT_EQ(r[1] + r[5], 400.0) << "t = " << r[0];
    drained = std::max(drained, r[5]);
  }
  EXPECT_GT(drained, 20.0);  // the orifice did let particles out
  EXPECT_EQ(outcome_->manifest["results"]["removed"].get<double>() + outcome_->manifest["results"]["particles"].get<double>(),
            400.0);
}

TEST_F(TinySilo, FlowRateIsPositiveAndSteadyInTheWindow) {
  const auto& silo = outcome_->manifest["results"]["silo"];
  const double rate = silo["flow_rate"]["rate"], error = silo["flow_rate"]["uncertainty"];
  EXPECT_GT(rate, 0.0);
  // Steady: the cumulative outflow is a straight line over the window within its own noise. Fit the
  // two halves of the window separately; their rates differ by no more than four standard errors.
  const auto flow = read_csv(outcome_->dir + "/flow_rate.csv");  // time since opening, removed
  auto rate_between = [&](double a, double b) {
    double na = -1, nb = -1, ta = 0, tb = 0;
    for (const auto& r : flow) {
      if (na < 0 && r[0] >= a) na = r[1], ta = r[0];
      if (r[0] <= b) nb = r[1], tb = r[0];
    }
    return (nb - na) / (tb - ta);
  };
  const double first = rate_between(2, 5), second = rate_between(5, 8);
  EXPECT_NEAR(first, second, 4.0 * error * std::sqrt(2.0) + 0.25 * rate) << first << " vs " << second;
}

TEST_F(TinySilo, DownwardVelocityPeaksOverTheOrifice) {
  const auto rows = read_csv(outcome_->dir + "/profiles.csv");  // z, x, v_down, uncertainty, samples
  double centre = 0, edge = 0;
  int n_centre = 0, n_edge = 0;
  for (const auto& r : rows) {
    if (r[0] != 2) continue;
    if (std::fabs(r[1]) < 1.5) centre += r[2], ++n_centre;
    if (std::fabs(r[1]) > 4.0) edge += r[2], ++n_edge;
  }
  ASSERT_GT(n_centre, 0);
  ASSERT_GT(n_edge, 0);
  EXPECT_GT(centre / n_centre, 3.0 * std::max(edge / n_edge, 1e-3));
}

TEST_F(TinySilo, PackingIsReportedAndSaved) {
  const auto& packing = outcome_->manifest["results"]["packing"];
  EXPECT_GT(packing["bulk_fraction"].get<double>(), 0.5);  // a settled random packing, not the loose fill
  EXPECT_LT(packing["bulk_fraction"].get<double>(), 0.66);
  EXPECT_TRUE(std::filesystem::exists(outcome_->dir + "/packing.dump"));
  EXPECT_TRUE(std::filesystem::exists(outcome_->dir + "/packing.json"));
  EXPECT_TRUE(std::filesystem::exists(outcome_->dir + "/snapshots"));
}

}  // namespace
}  // namespace sfrdem::testing

namespace sfrdem::testing {
namespace {

// A window of one pair of frames measures profiles but no error: the run ends with its results and
// its report, its errors null, rather than failing on them.
TEST(SiloShortWindow, AWindowTooShortForAnErrorStillEndsWithItsResults) {
  const nlohmann::json scene = with_one_frame_pair_window(tiny_silo(), 2);
  SceneOutcome out;
  ASSERT_NO_THROW(out = run_scene(scene, fresh_folder("silo-short-window")));
  EXPECT_TRUE(out.manifest["results"]["comparison"].contains("heights"));
  EXPECT_TRUE(std::filesystem::exists(out.dir + "/report.md"));
}

}  // namespace
}  // namespace sfrdem::testing
