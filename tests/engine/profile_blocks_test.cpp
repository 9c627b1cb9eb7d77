// Block averaging: the standard error of a bin (or of a quantity fitted per block) is the spread of
// its block values over sqrt(blocks). On synthetic noisy data it must cover the truth as often as
// the Student t distribution with blocks - 1 degrees of freedom says.
#include "engine/displacement_profiles.hpp"
#include "engine/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sfrdem {
namespace {

TEST(BlockEstimate, MeanAndStandardErrorOfBlockValues) {
  const std::vector<double> values{1.0, 2.0, 3.0, 4.0};
  const BlockEstimate e = estimate_from_blocks(values);
  EXPECT_EQ(e.blocks, 4);
  EXPECT_DOUBLE_EQ(e.mean, 2.5);
  // sample variance (n - 1) = 5/3; standard error = sqrt(5/3 / 4)
  EXPECT_DOUBLE_EQ(e.standard_error, std::sqrt(5.0 / 12.0));
  EXPECT_TRUE(std::isnan(estimate_from_blocks(std::vector<double>{1.0}).standard_error));
}

TEST(TimeBlocks, PairsGoToTheBlockOfTheirMidpoint) {
  const TimeBlocks w{120.0, 200.0, 10};
  EXPECT_EQ(w.block_of(120.0, 122.0), 0);
  EXPECT_EQ(w.block_of(126.0, 129.0), 0);  // midpoint 127.5
  EXPECT_EQ(w.block_of(126.0, 130.0), 1);  // midpoint 128 opens block 1 (blocks are 8 tau)
  EXPECT_EQ(w.block_of(198.0, 200.0), 9);
  EXPECT_FALSE(w.block_of(118.0, 120.0));
  EXPECT_FALSE(w.block_of(200.0, 202.0));
}

// P(|T| < 1) for Student's t with nu degrees of freedom, by Simpson's rule on its density.
double t_within_one(int nu) {
  const double norm = std::exp(std::lgamma(0.5 * (nu + 1)) - std::lgamma(0.5 * nu)) / std::sqrt(nu * std::numbers::pi);
  const auto density = [&](double t) { return norm * std::pow(1.0 + t * t / nu, -0.5 * (nu + 1)); };
  const int n = 2000;
  double sum = density(-1.0) + density(1.0);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * density(-1.0 + 2.0 * k / n);
  return sum * (2.0 / n) / 3.0;
}

double normal(Random& random) {
  // Box-Muller; 1 - u keeps the logarithm finite.
  return std::sqrt(-2.0 * std::log(1.0 - random.uniform())) * std::cos(2.0 * std::numbers::pi * random.uniform());
}

double true_flow(double x) { return 2.0 * std::exp(-x * x / 80.0) / std::sqrt(80.0 * std::numbers::pi); }

TEST(BlockEstimate, StandardErrorCoversTheTruthAtTheStudentTRate) {
  SiloProfileSettings settings;  // 120..200 in 10 blocks; pairs every 2 tau: 4 pairs per block
  settings.heights = {10.0};
  settings.x_lo = -30.0;
  settings.x_hi = 30.0;
  const int seeds = 100, bins = 60, per_bin = 4;
  const double noise = 0.03;  // d/tau; 10 sigma below the 0.3 that would push a midpoint out of the slice
  int bins_covered = 0, widths_covered = 0;
  double truth_weight = 0.0, truth_second = 0.0;
  for (int bin = 0; bin < bins; ++bin) {
    const double x = -29.5 + bin;
    truth_weight += true_flow(x);
    truth_second += x * x * true_flow(x);
  }
  const double true_width2 = truth_second / truth_weight;
  for (int seed = 0; seed < seeds; ++seed) {
    Random random(1000 + seed);
    SiloVelocityProfiles profiles(settings);
    std::uint64_t step = 0;
    for (double t = 120.0; t < 200.0; t += 2.0) {
      PositionFrame a, b;
      a.step = step++, a.time = t;
      b.step = step++, b.time = t + 2.0;
      std::uint64_t id = 1;
      for (int bin = 0; bin < bins; ++bin)
        for (int k = 0; k < per_bin; ++k, ++id) {
          const double x = -29.5 + bin;
          const double u_down = true_flow(x) + noise * normal(random);
          a.id.push_back(id), a.x.push_back(Vec3(x, 0.5 + k, 10.2));
          b.id.push_back(id), b.x.push_back(Vec3(x, 0.5 + k, 10.2 - 2.0 * u_down));
        }
      profiles.add_pair(a, b);
    }
    const sfr::Profile p = profiles.velocity_profile(0);
    for (int bin = 0; bin < bins; ++bin) {
      ASSERT_EQ(p.samples[bin], 40.0 * per_bin);
      if (std::abs(p.value[bin] - true_flow(p.position[bin])) < p.uncertainty[bin]) ++bins_covered;
    }
    // A quantity fitted per block (issue 5 fits the half-width this way): here the mean-square width.
    std::vector<double> widths;
    for (const auto& block : profiles.block_velocity_profiles(0)) {
      double weight = 0.0, second = 0.0;
      for (std::size_t k = 0; k < block.size(); ++k) {
        weight += block.value[k];
        second += block.position[k] * block.position[k] * block.value[k];
      }
      widths.push_back(second / weight);
    }
    const BlockEstimate width = estimate_from_blocks(widths);
    if (std::abs(width.mean - true_width2) < width.standard_error) ++widths_covered;
  }
  // Equal samples per block and Gaussian noise make (mean - truth) / standard error exactly t with 9
  // degrees of freedom: P(|t| < 1) = 0.6567. The bins are independent, so the count covered is
  // binomial; allow 4 of its standard deviations.
  EXPECT_NEAR(t_within_one(1), 0.5, 1e-9);  // the Cauchy distribution: 2 atan(1) / pi
  const double p = t_within_one(9);
  RecordProperty("bins_covered", bins_covered);
  RecordProperty("widths_covered", widths_covered);
  const double n = seeds * bins;
  EXPECT_NEAR(bins_covered, p * n, 4.0 * std::sqrt(n * p * (1.0 - p)));
  // The width is a ratio of noisy sums, close to normal at this noise; same binomial allowance.
  EXPECT_NEAR(widths_covered, p * seeds, 4.0 * std::sqrt(seeds * p * (1.0 - p)));
}

}  // namespace
}  // namespace sfrdem
