// Replicas combined: honest errors give the coverage that max(1, Birge ratio) promises, errors that
// are too small are caught by the chi^2 check and repaired by the Birge ratio, and the chi^2 tail
// matches the tables.
#include "measure/replicas.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sfrdem::measure {
namespace {

struct ReplicaTrials {
  double one_sigma = 0, two_sigma = 0, small_p = 0;
};

// `count` replicas of truth 0 scattering by 1, each claiming an error `claimed`.
ReplicaTrials trials(int count, double claimed, int realisations) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> normal;
  ReplicaTrials t;
  for (int k = 0; k < realisations; ++k) {
    std::vector<double> v(count), e(count, claimed);
    for (double& x : v) x = normal(rng);
    const ReplicaEstimate r = combine_replicas(v, e);
    t.one_sigma += std::abs(r.mean) < r.standard_error ? 1.0 / realisations : 0.0;
    t.two_sigma += std::abs(r.mean) < 2.0 * r.standard_error ? 1.0 / realisations : 0.0;
    t.small_p += r.consistency_p < 0.05 ? 1.0 / realisations : 0.0;
  }
  return t;
}

TEST(Replicas, HonestErrorsCoverAtTheRateOfTheBirgeRule) {
  // With the errors right, SE = sigma / sqrt(R) max(1, s / sigma), x-bar independent of s: for R = 4 the
  // coverage is E[2 Phi(max(1, s/sigma)) - 1] = 0.728 (one sigma) and 0.966 (two), computed from 4e6
  // draws. Tolerance: 3.5 binomial standard deviations of 2000 realisations.
  const ReplicaTrials t = trials(4, 1.0, 2000);
  EXPECT_NEAR(t.one_sigma, 0.728, 0.035);
  EXPECT_NEAR(t.two_sigma, 0.966, 0.014);
  EXPECT_NEAR(t.small_p, 0.05, 0.017);  // the chi^2 check fires at its nominal rate
}

TEST(Replicas, ErrorsThreeTimesTooSmallAreCaughtAndRepaired) {
  // Claimed errors of 1/3: the runs' own errors alone would cover P(|Z| < 1/3) = 0.26. The chi^2 check
  // flags most such sets, and the Birge ratio brings the coverage back to that of the sample scatter
  // alone with 3 degrees of freedom, P(|t_3| < 1) = 0.609 (one sigma) and P(|t_3| < 2) = 0.861.
  const ReplicaTrials t = trials(4, 1.0 / 3.0, 2000);
  EXPECT_GT(t.small_p, 0.8);
  EXPECT_NEAR(t.one_sigma, 0.609, 0.04);
  EXPECT_NEAR(t.two_sigma, 0.861, 0.03);
}

TEST(Replicas, OneReplicaKeepsItsOwnError) {
  const ReplicaEstimate r = combine_replicas({1.5, NAN}, {0.2, 0.1});
  EXPECT_EQ(r.replicas, 1);
  EXPECT_EQ(r.mean, 1.5);
  EXPECT_EQ(r.standard_error, 0.2);
  EXPECT_TRUE(std::isnan(r.scatter_error));
}

TEST(Replicas, RefusesMismatchedOrEmptyInput) {
  EXPECT_THROW(combine_replicas({1.0, 2.0}, {0.1}), std::invalid_argument);
  EXPECT_THROW(combine_replicas({NAN}, {0.1}), std::invalid_argument);
  EXPECT_THROW(combine_replicas({1.0}, {0.0}), std::invalid_argument);
}

TEST(Replicas, ChiSquaredTailMatchesTheTables) {
  // 95 % points of chi^2 with 1, 2, 10 and 50 degrees of freedom; the mean of chi^2_1; x = 0.
  EXPECT_NEAR(chi2_upper_tail(3.841459, 1), 0.05, 1e-6);
  EXPECT_NEAR(chi2_upper_tail(5.991465, 2), 0.05, 1e-6);
  EXPECT_NEAR(chi2_upper_tail(18.307038, 10), 0.05, 1e-6);
  EXPECT_NEAR(chi2_upper_tail(67.504807, 50), 0.05, 1e-6);
  EXPECT_NEAR(chi2_upper_tail(1.0, 1), 0.3173105, 1e-6);
  EXPECT_EQ(chi2_upper_tail(0.0, 3), 1.0);
}

}  // namespace
}  // namespace sfrdem::measure
