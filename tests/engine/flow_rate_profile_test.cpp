// The silo's flow rate from the cumulative count of removed particles.
#include "engine/flow_rate_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace sfrdem {
namespace {

TEST(FlowRateSeries, SteadyDischargeGivesItsRateAndNoSpread) {
  FlowRateSeries series;
  // 90 particles per tau, recorded every 2 tau as a whole count (a Beverloo-sized silo, dem.md §4.3).
  for (int k = 0; k <= 150; ++k) series.record(2.0 * k, static_cast<std::uint64_t>(180 * k));
  const FlowRate rate = series.rate(120.0, 200.0);
  EXPECT_DOUBLE_EQ(rate.rate, 90.0);
  EXPECT_EQ(rate.removed, 7200u);
  EXPECT_DOUBLE_EQ(rate.duration, 80.0);
  EXPECT_EQ(rate.blocks, 10);
  EXPECT_EQ(rate.standard_error, 0.0);
}

TEST(FlowRateSeries, BlockSpreadGivesTheStandardError) {
  FlowRateSeries series;
  // Alternating blocks of 8 tau at 80 and 100 per tau; records every 2 tau.
  std::uint64_t removed = 0;
  series.record(0.0, 0);
  for (int k = 1; k <= 40; ++k) {
    removed += ((k - 1) / 4) % 2 ? 200 : 160;
    series.record(2.0 * k, removed);
  }
  const FlowRate rate = series.rate(0.0, 80.0, 10);
  EXPECT_DOUBLE_EQ(rate.rate, 90.0);
  // Block rates 80, 100, ... : sample std sqrt(10 * 100 / 9), over sqrt(10).
  EXPECT_NEAR(rate.standard_error, std::sqrt(1000.0 / 9.0) / std::sqrt(10.0), 1e-12);
  // With fewer intervals than blocks, each interval is a block.
  EXPECT_EQ(series.rate(0.0, 6.0, 10).blocks, 3);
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
