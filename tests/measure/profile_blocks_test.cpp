// Profile errors: the standard error of a bin, or of a quantity read off the pooled profile, is the
// blocked jackknife over the fine time blocks. On synthetic noisy data with one block per pair of
// frames it must cover the truth as often as a t distribution with the degrees of freedom of the
// chosen level says: between P(|t_4| < 1) (five groups, the fewest allowed) and P(|Z| < 1).
#include "measure/displacement_profiles.hpp"
#include "measure/profile_uncertainty.hpp"
#include "engine/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sfrdem {
namespace {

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

TEST(ProfileErrors, CoverTheTruthAtTheRateOfTheirDegreesOfFreedom) {
  SiloProfileSettings settings;  // 120..200; pairs every 2 tau, one block per pair
  settings.window.count = 40;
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
    // A quantity read off the pooled profile: here the mean-square width.
    const auto width2 = [](const sfr::Profile& q) {
      double weight = 0.0, second = 0.0;
      for (std::size_t k = 0; k < q.size(); ++k) {
        weight += q.value[k];
        second += q.position[k] * q.position[k] * q.value[k];
      }
      return second / weight;
    };
    const measure::BlockedError width = measure::profile_quantity_error(
        profiles.blocks(), [&](int first, int last) { return profiles.velocity_profile(0, {0, 40}, {first, last}); },
        width2);
    if (std::abs(width.value - true_width2) < width.standard_error) ++widths_covered;
  }
  // The bins are independent, so the count covered is binomial; allow 4 of its standard deviations
  // beyond either end of the bracket.
  EXPECT_NEAR(t_within_one(1), 0.5, 1e-9);  // the Cauchy distribution: 2 atan(1) / pi
  const double lowest = t_within_one(4), highest = std::erf(1.0 / std::sqrt(2.0));
  RecordProperty("bins_covered", bins_covered);
  RecordProperty("widths_covered", widths_covered);
  const double n = seeds * bins;
  EXPECT_GT(bins_covered, lowest * n - 4.0 * std::sqrt(n * lowest * (1.0 - lowest)));
  EXPECT_LT(bins_covered, highest * n + 4.0 * std::sqrt(n * highest * (1.0 - highest)));
  // The width is a ratio of noisy sums, close to normal at this noise; same binomial allowance.
  EXPECT_GT(widths_covered, lowest * seeds - 4.0 * std::sqrt(seeds * lowest * (1.0 - lowest)));
  EXPECT_LT(widths_covered, highest * seeds + 4.0 * std::sqrt(seeds * highest * (1.0 - highest)));
}

}  // namespace
}  // namespace sfrdem
