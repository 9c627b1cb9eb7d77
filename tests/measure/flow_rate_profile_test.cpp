// The silo's flow rate from the cumulative count of removed particles.
#include "measure/flow_rate_profile.hpp"

#include "measure/blocked_jackknife.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace sfrdem {
namespace {

TEST(FlowRateSeries, SteadyDischargeGivesItsRateAndNoSpread) {
  FlowRateSeries series;
  // 90 particles per tau, recorded every 2 tau as a whole count (a Beverloo-sized silo, docs/physics/dem.md §4.3).
  for (int k = 0; k <= 150; ++k) series.record(2.0 * k, static_cast<std::uint64_t>(180 * k));
  const FlowRate rate = series.rate(120.0, 200.0);
  EXPECT_DOUBLE_EQ(rate.rate, 90.0);
  EXPECT_EQ(rate.removed, 7200u);
  EXPECT_DOUBLE_EQ(rate.duration, 80.0);
  EXPECT_EQ(rate.intervals, 40);
  EXPECT_NEAR(rate.standard_error, 0.0, 1e-12);
}

TEST(FlowRateSeries, ErrorIsTheBlockedJackknifeOfTheIntervalRates) {
  FlowRateSeries series;
  // Alternating stretches of 8 tau at 80 and 100 per tau, with noise; records every 2 tau. With equal
  // intervals the rate is the mean of the interval rates, so its error must be theirs (blocked_mean).
  std::uint64_t removed = 0;
  std::vector<double> interval_rates;
  series.record(0.0, 0);
  for (int k = 1; k <= 40; ++k) {
    const std::uint64_t n = (((k - 1) / 4) % 2 ? 200 : 160) + (k * 37) % 11;
    removed += n;
    interval_rates.push_back(n / 2.0);
    series.record(2.0 * k, removed);
  }
  const FlowRate rate = series.rate(0.0, 80.0);
  const measure::BlockedError expected = measure::blocked_mean(interval_rates);
  EXPECT_NEAR(rate.rate, expected.value, 1e-12);
  EXPECT_NEAR(rate.standard_error, expected.standard_error, 1e-12);
  EXPECT_EQ(rate.plateau, expected.plateau);
  // One interval has no error.
  EXPECT_TRUE(std::isnan(series.rate(0.0, 2.0).standard_error));
}

TEST(FlowRateSeries, BadRecordsAndEmptyWindowsAreRejected) {
  FlowRateSeries series;
  series.record(1.0, 5);
  EXPECT_THROW(series.record(1.0, 6), std::invalid_argument);
  EXPECT_THROW(series.record(2.0, 4), std::invalid_argument);
  EXPECT_THROW(series.rate(0.0, 10.0), std::invalid_argument);  // one record only
  series.record(3.0, 9);
  EXPECT_THROW(series.rate(5.0, 10.0), std::invalid_argument);
}

TEST(FlowRateSeries, SaveAndLoadRoundTrip) {
  FlowRateSeries series;
  for (int k = 0; k < 20; ++k) series.record(0.1 * k + 1.0 / 3.0, static_cast<std::uint64_t>(k * k));
  std::stringstream state;
  series.save(state);
  FlowRateSeries loaded;
  loaded.load(state);
  EXPECT_EQ(loaded.records(), series.records());
  std::stringstream cut(state.str().substr(0, 30));
  EXPECT_THROW(loaded.load(cut), std::runtime_error);
}

}  // namespace
}  // namespace sfrdem
