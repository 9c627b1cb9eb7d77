// The blocked jackknife: on synthetic series of known truth, its error covers the truth at the rate a
// standard error promises, where the naive error of single samples does not; it says when a window is
// too short for its correlation time; and it works for a nonlinear quantity (a ratio of sums).
#include "measure/blocked_jackknife.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sfrdem::measure {
namespace {

// A stationary AR(1) series x_t = phi x_{t-1} + e_t with unit innovations: mean 0, integrated
// autocorrelation time tau = (1 + phi) / (2 (1 - phi)) samples.
std::vector<double> ar1(std::mt19937_64& rng, int n, double phi) {
  std::normal_distribution<double> normal;
  std::vector<double> x(n);
  x[0] = normal(rng) / std::sqrt(1.0 - phi * phi);
  for (int t = 1; t < n; ++t) x[t] = phi * x[t - 1] + normal(rng);
  return x;
}

struct Coverage {
  double one_sigma = 0, two_sigma = 0, naive_one_sigma = 0, plateau = 0;
};

Coverage coverage_of_ar1(double phi, int n, int realisations) {
  std::mt19937_64 rng(20261217);
  Coverage c;
  for (int k = 0; k < realisations; ++k) {
    const BlockedError e = blocked_mean(ar1(rng, n, phi));
    const double error = std::abs(e.value);  // the truth is 0
    c.one_sigma += error < e.standard_error ? 1.0 / realisations : 0.0;
    c.two_sigma += error < 2.0 * e.standard_error ? 1.0 / realisations : 0.0;
    c.naive_one_sigma += error < e.levels.front().standard_error ? 1.0 / realisations : 0.0;
    c.plateau += e.plateau ? 1.0 / realisations : 0.0;
  }
  return c;
}

TEST(BlockedJackknife, CoversTheTruthOfACorrelatedSeriesAtTheStatedRate) {
  // phi = 0.8: tau = 4.5 samples, so single samples understate the error by sqrt(2 tau) = 3. With
  // N = 1024 the criterion picks groups of 64 (16 groups): a t distribution with 15 degrees of freedom
  // and a batch-means bias of -3.5 % in the error give P(|t| < 0.965) = 0.655 and P(|t| < 1.93) = 0.927.
  // Tolerances: three binomial standard deviations of 400 realisations (0.024 and 0.013).
  const Coverage c = coverage_of_ar1(0.8, 1024, 400);
  EXPECT_NEAR(c.one_sigma, 0.655, 0.072);
  EXPECT_NEAR(c.two_sigma, 0.927, 0.039);
  // The error of single samples covers only P(|Z| < 1/3) = 0.26: the test can tell the two apart.
  EXPECT_NEAR(c.naive_one_sigma, 0.26, 0.07);
  EXPECT_GT(c.plateau, 0.9);
}

TEST(BlockedJackknife, SaysWhenTheWindowIsTooShortForItsCorrelationTime) {
  // phi = 0.99: tau = 99.5 samples; the plateau needs groups longer than N / 8 of a 1024-sample series.
  const Coverage c = coverage_of_ar1(0.99, 1024, 100);
  EXPECT_LT(c.plateau, 0.05);
}

TEST(BlockedJackknife, IndependentSamplesNeedNoGrouping) {
  // phi = 0: every level estimates the same error, so the criterion stops at its smallest group,
  // L^3 > 2 N: 32 for N = 4096 (64 if the noisy ratio se_L / se_1 came out above 1.3).
  std::mt19937_64 rng(7);
  const BlockedError e = blocked_mean(ar1(rng, 4096, 0.0));
  EXPECT_TRUE(e.plateau);
  EXPECT_LE(e.group_length, 64);
  // sigma / sqrt(N), to three times the 6.3 % scatter of an error from 128 groups.
  EXPECT_NEAR(e.standard_error, 1.0 / 64.0, 0.19 / 64.0);
}

TEST(BlockedJackknife, AnswersForANonlinearQuantity) {
  // Blocks each hold a random number of samples with a random sum; the quantity is the pooled mean
  // sum / count (what a profile bin is). Over many realisations the jackknife error matches the
  // spread of the estimate itself: within three times the 4.1 % to which 300 realisations give a
  // standard deviation.
  std::mt19937_64 rng(11);
  std::poisson_distribution<int> counts(20);
  std::normal_distribution<double> sample(2.0, 1.0);
  const int blocks = 64, realisations = 300;
  double sum_values = 0, sum_squares = 0, mean_variance = 0;
  for (int k = 0; k < realisations; ++k) {
    std::vector<double> n(blocks), s(blocks);
    for (int b = 0; b < blocks; ++b) {
      n[b] = counts(rng);
      for (int i = 0; i < n[b]; ++i) s[b] += sample(rng);
    }
    const auto without = [&](int first, int last) {
      double ns = 0, ss = 0;
      for (int b = 0; b < blocks; ++b)
        if (b < first || b >= last) ns += n[b], ss += s[b];
      return ss / ns;
    };
    const BlockedError e = blocked_jackknife(blocks, without);
    sum_values += e.value;
    sum_squares += e.value * e.value;
    mean_variance += e.standard_error * e.standard_error / realisations;
  }
  const double mean = sum_values / realisations;
  const double variance = (sum_squares / realisations - mean * mean) * realisations / (realisations - 1);
  EXPECT_NEAR(std::sqrt(mean_variance / variance), 1.0, 0.12);
  EXPECT_NEAR(mean, 2.0, 4.0 * std::sqrt(variance / realisations));
}

TEST(BlockedJackknife, ConstantDataHaveNoError) {
  const BlockedError e = blocked_mean(std::vector<double>(100, 3.5));
  EXPECT_EQ(e.value, 3.5);
  EXPECT_NEAR(e.standard_error, 0.0, 1e-12);  // zero up to the rounding of the sums
  EXPECT_TRUE(e.plateau);
}

TEST(BlockedJackknife, AQuantityThatCannotBeMeasuredHasNoError) {
  const BlockedError e = blocked_jackknife(32, [](int, int) { return NAN; });
  EXPECT_TRUE(std::isnan(e.standard_error));
  EXPECT_FALSE(e.plateau);
}

TEST(BlockedJackknife, RefusesTooFewBlocks) {
  EXPECT_THROW(blocked_mean({1.0}), std::invalid_argument);
  EXPECT_THROW(blocked_mean({1.0, 2.0, 3.0}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace sfrdem::measure
