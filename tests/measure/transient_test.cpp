// Transient detection on synthetic relaxations: MSER cuts away the decaying start until the bias left
// in the kept mean is below its error, where the mean of everything is biased by several errors; a
// stationary series loses little; a drift still going on is reported as not settled.
#include "measure/transient.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sfrdem::measure {
namespace {

// n blocks of a quantity relaxing from m + amplitude to m with time constant `decay` blocks, plus
// independent noise of 1, then drifting by `drift` per block.
std::vector<double> relaxation(std::mt19937_64& rng, int n, double amplitude, double decay, double drift = 0.0) {
  std::normal_distribution<double> normal;
  std::vector<double> y(n);
  for (int i = 0; i < n; ++i) y[i] = 1.0 + amplitude * std::exp(-i / decay) + drift * i + normal(rng);
  return y;
}

TEST(Transient, CutsARelaxationDownToABiasBelowItsError) {
  // Amplitude 8 noise units decaying over 6 of 60 blocks. The mean of every block is biased by
  // 8 / (1 - e^(-1/6)) / 60 = 0.87, 6.7 of its standard errors (0.13). MSER minimises the squared
  // error of the kept mean, bias included, so it stops cutting where the bias left is about the size
  // of the standard error, not below it: over 300 realisations the mean bias left must be under the
  // mean standard error (and, as a gross check, under a fifth of the uncut bias).
  std::mt19937_64 rng(3);
  double bias = 0, error = 0, full_bias = 0;
  int cut_in_range = 0;
  const int realisations = 300;
  for (int k = 0; k < realisations; ++k) {
    const auto y = relaxation(rng, 60, 8.0, 6.0);
    const TransientCut cut = detect_transient(y);
    bias += (cut.mean - 1.0) / realisations;
    error += cut.standard_error / realisations;
    cut_in_range += cut.first_kept >= 6 && cut.first_kept <= 30;
    double mean = 0;
    for (double v : y) mean += v / y.size();
    full_bias += (mean - 1.0) / realisations;
  }
  EXPECT_NEAR(full_bias, 0.87, 0.03);
  EXPECT_LT(std::abs(bias), error);
  EXPECT_LT(std::abs(bias), 0.2 * full_bias);
  EXPECT_GE(cut_in_range, 0.95 * realisations);  // at 6 blocks the transient is still 3 noise units
}

TEST(Transient, AStationarySeriesKeepsMostOfItsBlocks) {
  std::mt19937_64 rng(5);
  int short_cuts = 0, settled = 0;
  const int realisations = 300;
  for (int k = 0; k < realisations; ++k) {
    const TransientCut cut = detect_transient(relaxation(rng, 60, 0.0, 1.0));
    short_cuts += cut.first_kept < 15;
    settled += cut.settled;
  }
  // MSER may cut a stationary series anywhere up to n/2 when the noise happens to favour it, but
  // mostly early; the trend test is at two sigma, so about 95 % pass (at least 90 % here).
  EXPECT_GE(short_cuts, 0.75 * realisations);
  EXPECT_GE(settled, 0.9 * realisations);
}

TEST(Transient, ADriftThatGoesOnIsNotSettled) {
  // A drift of 0.1 noise units per block over the last 30..60 blocks is 0.1 / (sqrt(12) / 30^1.5)
  // = 4.7 trend errors at least: nearly always caught.
  std::mt19937_64 rng(9);
  int unsettled = 0;
  for (int k = 0; k < 100; ++k) unsettled += !detect_transient(relaxation(rng, 60, 0.0, 1.0, 0.1)).settled;
  EXPECT_GE(unsettled, 95);
}

TEST(Transient, SkipsBlocksThatCouldNotBeMeasured) {
  std::vector<double> y = {9, 7, 5, NAN, 1, 1.1, 0.9, 1.0, NAN, 1.05, 0.95, 1.0};
  const TransientCut cut = detect_transient(y);
  EXPECT_GE(cut.first_kept, 3);
  EXPECT_NEAR(cut.mean, 1.0, 0.05);
  EXPECT_THROW(detect_transient({1, NAN, 2, NAN, 3}), std::invalid_argument);
}

}  // namespace
}  // namespace sfrdem::measure
