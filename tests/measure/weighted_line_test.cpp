// The campaign trend: a weighted straight line through synthetic cases (half-width against friction)
// recovers the slope with the coverage its error promises, scales the error up when the cases
// scatter more than their errors, and is exact on exact data.
#include "measure/weighted_line.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sfrdem::measure {
namespace {

const std::vector<double> kFrictions = {0.1, 0.3, 0.5, 0.7, 0.9};

double slope_coverage(double scatter, double claimed, double sigmas, int realisations) {
  std::mt19937_64 rng(17);
  std::normal_distribution<double> normal;
  int covered = 0;
  for (int k = 0; k < realisations; ++k) {
    std::vector<double> b, e(kFrictions.size(), claimed);
    for (double mu : kFrictions) b.push_back(1.0 + 0.1 * mu + scatter * normal(rng));
    const WeightedLineFit f = fit_weighted_line(kFrictions, b, e);
    covered += std::abs(f.slope - 0.1) < sigmas * f.slope_error;
  }
  return static_cast<double>(covered) / realisations;
}

TEST(WeightedLine, RecoversTheTrendOfSyntheticCasesWithItsStatedCoverage) {
  // Five cases with honest 1 % errors: the slope's error is independent of chi^2, so with the
  // max(1, Birge) rule (3 degrees of freedom) the coverage is E[2 Phi(max(1, sqrt(chi^2/3))) - 1] = 0.727
  // and 0.966 at two sigma (from 4e6 draws). Tolerance: 3.5 binomial sigmas of 2000 realisations.
  EXPECT_NEAR(slope_coverage(0.01, 0.01, 1.0, 2000), 0.727, 0.035);
  EXPECT_NEAR(slope_coverage(0.01, 0.01, 2.0, 2000), 0.966, 0.014);
}

TEST(WeightedLine, ScatterBeyondTheErrorsWidensTheTrendError) {
  // Errors claimed three times too small: unscaled, the slope would be covered P(|Z| < 1/3) = 0.26 of
  // the time; the Birge ratio restores the coverage of the scatter with 3 degrees of freedom,
  // P(|t_3| < 1) = 0.609.
  EXPECT_NEAR(slope_coverage(0.03, 0.01, 1.0, 2000), 0.609, 0.04);
}

TEST(WeightedLine, ExactOnExactData) {
  const WeightedLineFit f = fit_weighted_line({1, 2, 3, 4}, {3, 5, 7, 9}, {0.1, 0.2, 0.1, 0.3});
  EXPECT_NEAR(f.slope, 2.0, 1e-12);
  EXPECT_NEAR(f.intercept, 1.0, 1e-12);
  EXPECT_NEAR(f.chi2, 0.0, 1e-20);
  EXPECT_EQ(f.birge_ratio, 0.0);
  EXPECT_EQ(f.dof, 2);
  // The errors of an exact line are those of the weights alone: sqrt(1 / S_xx) about the weighted mean.
  double sw = 0, sx = 0, sxx = 0;
  for (auto [x, s] : {std::pair{1.0, 0.1}, {2.0, 0.2}, {3.0, 0.1}, {4.0, 0.3}}) sw += 1 / (s * s), sx += x / (s * s);
  for (auto [x, s] : {std::pair{1.0, 0.1}, {2.0, 0.2}, {3.0, 0.1}, {4.0, 0.3}}) sxx += (x - sx / sw) * (x - sx / sw) / (s * s);
  EXPECT_NEAR(f.slope_error, 1.0 / std::sqrt(sxx), 1e-12);
}

TEST(WeightedLine, LeavesOutUnmeasuredCasesAndRefusesTooFew) {
  const WeightedLineFit f = fit_weighted_line({0, 1, 2}, {0, NAN, 4}, {1, 1, 1});
  EXPECT_EQ(f.points, 2);
  EXPECT_NEAR(f.slope, 2.0, 1e-12);
  EXPECT_THROW(fit_weighted_line({1, 1}, {1, 2}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(fit_weighted_line({1, 2}, {1, 2}, {1}), std::invalid_argument);
}

}  // namespace
}  // namespace sfrdem::measure
