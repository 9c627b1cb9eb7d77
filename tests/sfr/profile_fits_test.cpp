// Profile reductions on synthetic profiles whose answer is known exactly: the fits must return it to
// rounding precision (the least-squares problems are well conditioned at these sizes).
#include "sfr/profile_fits.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace {

sfr::Profile sampled(double lo, double hi, double step, const auto& f, std::string quantity = "v") {
  sfr::Profile profile;
  profile.coordinate = "r";
  profile.quantity = std::move(quantity);
  for (double x = lo; x <= hi + 1e-9; x += step) {
    profile.position.push_back(x);
    profile.value.push_back(f(x));
  }
  return profile;
}

TEST(HalfWidthFit, RecoversAnExponentialExactly) {
  const double b = 1.37;
  const sfr::Profile profile = sampled(40.0, 60.0, 0.5, [&](double r) { return 0.8 * std::exp2(-(r - 40.0) / b); });
  const sfr::HalfWidthFit fit = sfr::fit_half_width(profile, {45.0, 58.0}, sfr::FitQuantity::linear);
  EXPECT_NEAR(fit.half_width, b, 1e-12);
  EXPECT_NEAR(fit.slope, -std::numbers::ln2 / b, 1e-13);
  EXPECT_NEAR(fit.intercept, std::log(0.8) + std::numbers::ln2 * 40.0 / b, 1e-10);
  EXPECT_EQ(fit.points, 25u);  // 45.5, ..., 57.5: the window 45 < r < 58 is open
  EXPECT_EQ(fit.skipped, 0u);
  EXPECT_LT(fit.residual_rms, 1e-12);
  EXPECT_DOUBLE_EQ(fit.window.lo, 45.0);
  EXPECT_EQ(fit.quantity, sfr::FitQuantity::linear);
}

TEST(HalfWidthFit, ConvertsBetweenLinearAndAngularVelocity) {
  // omega = v / r is an exponential times 1/r: fitting it must equal fitting log(v) - log(r).
  const double b = 1.2;
  const sfr::Profile linear = sampled(40.0, 60.0, 0.5, [&](double r) { return std::exp2(-(r - 40.0) / b); });
  const sfr::HalfWidthFit angular = sfr::fit_half_width(linear, {45.0, 58.0}, sfr::FitQuantity::angular);
  const sfr::Profile omega = sfr::to_angular(linear, 40.0);
  const sfr::HalfWidthFit direct = sfr::fit_half_width(omega, {45.0, 58.0}, sfr::FitQuantity::angular,
                                                       sfr::FitQuantity::angular);
  const sfr::HalfWidthFit back = sfr::fit_half_width(omega, {45.0, 58.0}, sfr::FitQuantity::linear,
                                                     sfr::FitQuantity::angular);
  EXPECT_NEAR(angular.half_width, direct.half_width, 1e-12);
  EXPECT_NEAR(back.half_width, b, 1e-12);
  EXPECT_LT(angular.half_width, b);  // 1/r steepens the decay
  EXPECT_EQ(angular.quantity, sfr::FitQuantity::angular);
  EXPECT_NEAR(sfr::to_linear(omega, 40.0).value[7], linear.value[7], 1e-15);
}

TEST(HalfWidthFit, SkipsNonPositiveValuesAndRefusesEmptyWindows) {
  sfr::Profile profile = sampled(40.0, 60.0, 0.5, [](double r) { return std::exp(-r); });
  profile.value[15] = -1e-9;  // 47.5 d: a noisy DEM bin
  profile.value[16] = 0.0;
  const sfr::HalfWidthFit fit = sfr::fit_half_width(profile, {45.0, 58.0}, sfr::FitQuantity::linear);
  EXPECT_EQ(fit.skipped, 2u);
  EXPECT_EQ(fit.points, 23u);
  EXPECT_NEAR(fit.half_width, std::numbers::ln2, 1e-12);
  EXPECT_THROW(sfr::fit_half_width(profile, {70.0, 80.0}, sfr::FitQuantity::linear), std::invalid_argument);
}

TEST(GaussianFit, RecoversTheVarianceOfASyntheticGaussian) {
  const double variance = 43.0;
  const sfr::Profile profile =
      sampled(-75.0, 75.0, 1.0, [&](double x) { return 0.06 * std::exp(-0.5 * (x - 1.7) * (x - 1.7) / variance); });
  const sfr::GaussianFit fit = sfr::fit_gaussian(profile, {-76.0, 76.0});
  EXPECT_TRUE(fit.converged);
  EXPECT_NEAR(fit.variance, variance, 1e-9 * variance);
  EXPECT_NEAR(fit.centre, 1.7, 1e-9);
  EXPECT_NEAR(fit.amplitude, 0.06, 1e-12);
  EXPECT_LT(fit.residual_rms, 1e-14);
  const sfr::GaussianFit centred = sfr::fit_gaussian(
      sampled(-40.0, 40.0, 0.5, [&](double x) { return 2.0 * std::exp(-0.5 * x * x / 9.0); }), {-41.0, 41.0}, 0.0);
  EXPECT_NEAR(centred.variance, 9.0, 1e-9);
  EXPECT_DOUBLE_EQ(centred.centre, 0.0);
}

TEST(MeanSquareWidth, OfASampledGaussianIsItsVariance) {
  // For a Gaussian sampled at spacing h << sigma the bin sum equals the integral up to
  // exp(-2 pi^2 sigma^2 / h^2) (Poisson summation): exact to rounding here.
  const sfr::Profile profile = sampled(-60.0, 60.0, 0.5, [](double x) { return std::exp(-0.5 * x * x / 30.0); });
  const sfr::MeanSquareWidth about_zero = sfr::mean_square_width(profile, {-61.0, 61.0}, 0.0);
  EXPECT_NEAR(about_zero.width2, 30.0, 1e-12);
  EXPECT_NEAR(about_zero.total, std::sqrt(2.0 * std::numbers::pi * 30.0), 1e-12);
  const sfr::MeanSquareWidth about_mean = sfr::mean_square_width(profile, {-61.0, 61.0});
  EXPECT_NEAR(about_mean.centre, 0.0, 1e-13);
  EXPECT_EQ(about_mean.points, profile.size());
}

TEST(LineFit, IsExactForALine) {
  const sfr::LineFit fit = sfr::fit_line({10.0, 30.0, 45.0}, {43.0, 123.0, 183.0});
  EXPECT_NEAR(fit.slope, 4.0, 1e-13);
  EXPECT_NEAR(fit.intercept, 3.0, 1e-12);
  EXPECT_THROW(sfr::fit_line({1.0}, {2.0}), std::invalid_argument);
}

}  // namespace
