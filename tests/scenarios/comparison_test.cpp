// The comparison recovers known differences from synthetic DEM profiles made from SFR profiles plus
// known noise, and its block-averaged uncertainty covers the truth at the rate statistics predicts.
#include "engine/random.hpp"
#include "io/config.hpp"
#include "scenarios/comparison/couette_comparison.hpp"
#include "scenarios/comparison/run_report.hpp"
#include "scenarios/comparison/silo_comparison.hpp"
#include "scenarios/scenario.hpp"
#include "sfr/couette_prediction.hpp"
#include "sfr/silo_prediction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>

namespace sfrdem::testing {
namespace {

io::Config scene_config(const std::string& scene) {
  return scenarios::load_scene(nlohmann::json{{"scenario", scene}}, "synthetic.json").config;
}

std::string scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sfrdem-comparison-" + name);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// Gaussian noise from the portable generator (Box-Muller).
double gaussian(Random& random) {
  const double u = std::max(random.uniform(), 1e-300), v = random.uniform();
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
}

// The arithmetic mean of block profiles, leaving out the blocks [first, last): what a measurement with
// equal samples per block re-pools.
measure::ProfileWithout mean_without(std::vector<sfr::Profile> blocks) {
  auto held = std::make_shared<const std::vector<sfr::Profile>>(std::move(blocks));
  return [held](int first, int last) {
    sfr::Profile p = held->front();
    std::fill(p.value.begin(), p.value.end(), 0.0);
    const int n = static_cast<int>(held->size()), used = n - (last - first);
    for (int b = 0; b < n; ++b)
      if (b < first || b >= last)
        for (std::size_t i = 0; i < p.size(); ++i) p.value[i] += (*held)[b].value[i] / used;
    return p;
  };
}

// The SFR H1 profile at d/2 bin centres over 40 < r < 60, with its decay changed from half-width b to
// b_true over the fit window, and multiplicative noise of relative size `noise`.
struct Synthetic {
  scenarios::CouetteMeasurement measured;
  double b_sfr, b_true;
};
Synthetic synthetic_couette(double stretch, double noise, int blocks, Random& random) {
  std::vector<double> r;
  for (double x = 40.25; x < 60.0; x += 0.5) r.push_back(x);
  sfr::CouetteParams params;
  params.fit_window = sfr::default_couette_fit_window(40.0, 60.0);
  const auto prediction = sfr::couette_prediction(params, r);
  const double b = prediction.h1.fit_linear.half_width, b_true = stretch * b;
  Synthetic s{{40.0, 60.0, 45.0, 58.0, {}, blocks, {}}, b, b_true};
  auto shaped = [&](double ri) { return std::exp(-std::log(2.0) * (ri - 40.0) * (1.0 / b_true - 1.0 / b)); };
  std::vector<sfr::Profile> per_block;
  for (int k = 0; k < blocks; ++k) {
    sfr::Profile p = prediction.h1.linear;
    for (std::size_t i = 0; i < r.size(); ++i) p.value[i] *= shaped(r[i]) * std::exp(noise * gaussian(random));
    per_block.push_back(p);
  }
  s.measured.linear_without = mean_without(per_block);
  s.measured.linear = s.measured.linear_without(0, 0);
  return s;
}

TEST(CouetteComparison, RecoversAKnownHalfWidthAndShape) {
  Random random(21);
  const Synthetic s = synthetic_couette(1.15, 0.02, 10, random);
  const auto c = scenarios::compare_couette(scene_config("couette"), s.measured, scratch("couette"));
  // The SFR side is the same prediction: its b is reproduced exactly.
  EXPECT_NEAR(c["sfr"]["half_width"]["linear"]["H1"].get<double>(), s.b_sfr, 1e-12);
  // The DEM side: 2 % noise per bin over 26 bins of the window moves b by well under 1 %.
  EXPECT_NEAR(c["half_width_dem"].get<double>(), s.b_true, 0.01 * s.b_true);
  // Its shape differs from H1 only by the changed decay, a straight line in ln v with slope
  // -(ln 2)(1/b_true - 1/b): after removing the mean, its rms over the window's 26 bins is the slope
  // times the standard deviation of the bin positions. The noise (2 %/sqrt(10) per bin) adds in quadrature.
  const double slope = -std::log(2.0) * (1.0 / s.b_true - 1.0 / s.b_sfr);
  double mean = 0, var = 0;
  int n = 0;
  for (double x = 45.25; x < 58.0; x += 0.5) mean += x, ++n;
  mean /= n;
  for (double x = 45.25; x < 58.0; x += 0.5) var += (x - mean) * (x - mean);
  const double expected = std::fabs(slope) * std::sqrt(var / n);
  EXPECT_NEAR(c["log_shape_error"]["H1"].get<double>(), expected, 0.01);
  EXPECT_GT(c["log_profile_error"]["H1"].get<double>(), c["log_shape_error"]["H1"].get<double>() - 1e-12);
  const std::string line = scenarios::verdict("b", c["half_width_dem"], c["half_width_dem_uncertainty"],
                                              c["half_width_sfr"], " d");
  EXPECT_NE(line.find("differ, DEM higher by"), std::string::npos) << line;  // 15 % wider, many sigma
}

TEST(CouetteComparison, IdenticalProfileAgrees) {
  Random random(3);
  const Synthetic s = synthetic_couette(1.0, 0.0, 10, random);
  const auto c = scenarios::compare_couette(scene_config("couette"), s.measured, scratch("couette-same"));
  EXPECT_NEAR(c["half_width_dem"].get<double>(), s.b_sfr, 1e-9);
  EXPECT_NEAR(c["log_profile_error"]["H1"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(c["dem"]["flat_stretch"].get<double>(), c["sfr"]["flat_stretch"]["H1"].get<double>(), 1e-9);
}

TEST(CouetteComparison, BlockUncertaintyCoversTheTruthAtTheExpectedRate) {
  // With 10 independent blocks the blocked jackknife settles on 10 or 5 groups, so b +- SE holds the
  // truth with a probability between P(|t_4| < 1) = 0.626 and P(|Z| < 1) = 0.683. Over 200 synthetic
  // runs the count is binomial (sd 6.7): allow 4 sd beyond either end.
  Random random(77);
  int covered = 0;
  const int runs = 200;
  for (int k = 0; k < runs; ++k) {
    const Synthetic s = synthetic_couette(1.1, 0.15, 10, random);
    const auto c = scenarios::compare_couette(scene_config("couette"), s.measured, scratch("couette-coverage"));
    // The truth of a finite-noise fit is the noise-free fit of the same shaped profile.
    covered += std::fabs(c["half_width_dem"].get<double>() - s.b_true) <= c["half_width_dem_uncertainty"].get<double>();
  }
  EXPECT_GT(covered, 0.626 * runs - 4.0 * std::sqrt(runs * 0.626 * 0.374));
  EXPECT_LT(covered, 0.683 * runs + 4.0 * std::sqrt(runs * 0.683 * 0.317));
}

TEST(SiloComparison, RecoversTheSfrWidthsFromANoisyCopy) {
  const io::Config config = scene_config("silo");
  sfr::SiloParams params;
  params.heights = {10, 15, 20, 25, 30};
  const auto prediction = sfr::silo_prediction(params);
  scenarios::SiloMeasurement m{75.0, 3.0, 62.2, params.heights, std::vector<bool>(params.heights.size(), true), {}, 10, {}};
  Random random(5);
  std::vector<measure::ProfileWithout> heights;
  for (const auto& h : prediction.heights) {
    std::vector<sfr::Profile> blocks;
    for (int b = 0; b < 10; ++b) {
      sfr::Profile p = h.smoothed;
      // A flux of 90 particles per tau, with 1 % noise on each bin.
      for (double& v : p.value) v *= 90.0 * (1.0 + 0.01 * gaussian(random));
      blocks.push_back(p);
    }
    heights.push_back(mean_without(blocks));
    m.profiles.push_back(heights.back()(0, 0));
  }
  m.profile_without = [&](std::size_t h, int first, int last) { return heights[h](first, last); };
  const auto c = scenarios::compare_silo(config, m, scratch("silo"));
  const double slope = c["dem"]["width2_slope"], slope_sfr = c["sfr"]["width2_slope"];
  EXPECT_NEAR(slope, slope_sfr, 4.0 * c["dem"]["width2_slope_uncertainty"].get<double>() + 1e-9);
  EXPECT_NEAR(slope_sfr, 4.0, 0.05);  // Ls, as docs/physics/sfr.md 4.5 says (smoothing only moves the intercept)
  for (const auto& h : c["heights"]) {
    EXPECT_LT(h["profile_error"].get<double>(), 0.02) << h.dump();  // the 1 % noise, not a shape change
    EXPECT_NEAR(h["width2_dem"].get<double>(), h["width2_sfr"].get<double>(), 0.01 * h["width2_sfr"].get<double>());
  }
}

}  // namespace
}  // namespace sfrdem::testing
