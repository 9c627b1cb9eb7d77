// The silo solution (docs/physics/sfr.md §4.3-4.5, §6.2). The spectral series are summed until exp(lambda z) < 1e-18,
// so values carry rounding errors only (~1e-15); the tolerances below are set by the physics being
// tested (e.g. the side-wall term, which the identities neglect).
#include "expect_digits.hpp"

#include "sfr/silo_closed_form.hpp"
#include "sfr/silo_prediction.hpp"
#include "sfr/quadrature.hpp"
#include "sfr/silo_solution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

const sfr::SpotCoefficients spots{4.0, 1.0};

TEST(SiloSolution, MeanSquareWidthGrowsAsLsTimesHeight) {
  // W^2(z) = a^2/3 + Ls z for the full equation, away from the side walls. With walls at +-150 d the wall
  // term is below 1e-12 d^2 up to z = 60 d.
  for (double a : {0.0, 3.0, 6.0}) {
    const sfr::SiloSpotSolution wide(150.0, a, spots, sfr::SiloEquation::full);
    for (double z : {1.0, 10.0, 30.0, 60.0}) {
      const double expected = a * a / 3.0 + 4.0 * z;
      EXPECT_NEAR(wide.mean_square_width(z), expected, 1e-6 * expected) << a << " " << z;
    }
  }
  // The thesis geometry (walls at +-75 d): 43 and 123 d^2 for a = 3 d, 40 and 120 for a point orifice.
  const sfr::SiloSpotSolution silo(75.0, 3.0, spots, sfr::SiloEquation::full);
  EXPECT_NEAR(silo.mean_square_width(10.0), 43.0, 1e-6 * 43.0);
  EXPECT_DIGITS(silo.mean_square_width(30.0), "123.0");
  const sfr::SiloSpotSolution point(75.0, 0.0, spots, sfr::SiloEquation::full);
  EXPECT_NEAR(point.mean_square_width(10.0), 40.0, 1e-6 * 40.0);
  EXPECT_DIGITS(point.mean_square_width(30.0), "120.0");
}

TEST(SiloSolution, SideWallTermAccountsForTheRemainder) {
  // dW^2/dz = Ls - 2 D L (rho(L) + rho(-L)) exactly. At +-75 d the wall term is what separates W^2(30 d)
  // from 123 d^2 (2.7e-4 d^2): integrating the exact slope closes the gap to quadrature precision.
  const sfr::SiloSpotSolution silo(75.0, 3.0, spots, sfr::SiloEquation::full);
  const double rise = sfr::integrate([&](double z) { return silo.mean_square_width_slope(z); }, 1.0, 30.0, 24, 8);
  EXPECT_NEAR(silo.mean_square_width(30.0) - silo.mean_square_width(1.0), rise, 1e-10);
  EXPECT_GT(123.0 - silo.mean_square_width(30.0), 1e-4);  // the wall effect is real at this height
}

TEST(SiloSolution, SmoothingAddsTheKernelVarianceToTheWidth) {
  // The moment of the smoothed velocity computed from a fine binned profile (bin estimator W^2 + h^2/12 +
  // O(h^4)), against W^2 + <x^2>_w. This checks the mode-by-mode 2D smoothing factors, z included.
  const sfr::SiloSpotSolution silo(150.0, 3.0, spots, sfr::SiloEquation::full);
  for (const auto& w : {sfr::InfluenceFunction::gaussian(1.0, std::numeric_limits<double>::infinity()),
                        sfr::InfluenceFunction::gaussian(1.0, 4.0), sfr::InfluenceFunction::disc(4.0)}) {
    const double h = 0.05;
    std::vector<double> edges;
    for (int i = 0; i <= 6000; ++i) edges.push_back(-150.0 + h * i);
    const std::vector<double> v = silo.bin_velocities(edges, 30.0, &w);
    double total = 0.0;
    double second = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double x = 0.5 * (edges[i] + edges[i + 1]);
      total += v[i] * h;
      second += x * x * v[i] * h;
    }
    EXPECT_NEAR(total, 1.0, 1e-12);
    EXPECT_NEAR(second / total - h * h / 12.0, 123.0 + w.x_variance(), 1e-6 * 124.0);
  }
}

TEST(SiloSolution, ParabolicSeriesEqualsTheImageSumOfTheClosedForms) {
  for (double a : {0.0, 3.0}) {
    const sfr::SiloSpotSolution silo(30.0, a, spots, sfr::SiloEquation::parabolic);
    for (double z : {2.0, 10.0, 60.0}) {
      for (double x : {-30.0, -12.3, 0.0, 2.9, 3.1, 29.0}) {
        const double closed = sfr::parabolic_silo_velocity(x, z, 4.0, a, 30.0);
        EXPECT_NEAR(silo.downward_velocity(x, z), closed, 1e-14) << a << " " << z << " " << x;
      }
    }
  }
  // Without walls the point orifice gives the thesis' Gaussian, eq 6.13.
  EXPECT_NEAR(sfr::parabolic_silo_velocity(1.5, 10.0, 4.0, 0.0, std::numeric_limits<double>::infinity()),
              std::exp(-2.25 / 80.0) / std::sqrt(80.0 * std::numbers::pi), 1e-16);
}

TEST(SiloSolution, FiniteOrificeConvergesToThePointOrificeGaussian) {
  // The erf profile of a uniform orifice |x| < a tends to the point Gaussian as a -> 0 with error O(a^2):
  // halving a must quarter the difference.
  const auto difference = [](double a) {
    double worst = 0.0;
    for (double x = -20.0; x <= 20.0; x += 0.25) {
      worst = std::max(worst, std::abs(sfr::parabolic_silo_velocity(x, 10.0, 4.0, a, 75.0) -
                                       sfr::parabolic_silo_velocity(x, 10.0, 4.0, 0.0, 75.0)));
    }
    return worst;
  };
  const double order = std::log2(difference(1.0) / difference(0.5));
  EXPECT_NEAR(order, 2.0, 0.05);
  // Far above the orifice the full-equation profile also approaches the Gaussian of variance Ls z.
  const sfr::SiloSpotSolution full(300.0, 0.0, spots, sfr::SiloEquation::full);
  double previous = 1.0;
  for (double z : {10.0, 40.0, 160.0}) {
    const double peak = 1.0 / std::sqrt(2.0 * std::numbers::pi * 4.0 * z);
    double worst = 0.0;
    for (double x = -3.0 * std::sqrt(4.0 * z); x <= 3.0 * std::sqrt(4.0 * z); x += 0.5) {
      worst = std::max(worst, std::abs(full.downward_velocity(x, z) -
                                       sfr::parabolic_silo_velocity(x, z, 4.0, 0.0, 300.0)));
    }
    EXPECT_LT(worst / peak, previous);
    previous = worst / peak;
  }
  EXPECT_LT(previous, 0.02);
}

TEST(SiloSolution, FullSeriesSolvesTheEllipticEquationAndItsBoundaryConditions) {
  // Fourth-order differences: first derivatives with h = 1e-3 (truncation ~h^4 f^(5)/30, rounding
  // ~eps f/h: both < 1e-12 f), second derivatives with h = 2e-2 (truncation ~h^4 f^(6)/90 < 1e-10 f at
  // z >= 2 d, rounding ~eps f/h^2 ~ 1e-12 f). Compared against 1e-8 of the local transport (Ls/dt) rho.
  const sfr::SiloSpotSolution silo(40.0, 3.0, spots, sfr::SiloEquation::full);
  const double D = spots.diffusivity();
  const auto d1 = [](const auto& f, double h) { return (f(-2 * h) - f(2 * h) + 8 * (f(h) - f(-h))) / (12 * h); };
  const auto d2 = [](const auto& f, double h) {
    return (-f(2 * h) + 16 * f(h) - 30 * f(0.0) + 16 * f(-h) - f(-2 * h)) / (12 * h * h);
  };
  for (double x : {-20.0, 0.0, 2.0, 7.5}) {
    for (double z : {2.0, 10.0}) {
      const auto along_x = [&](double dx) { return silo.density(x + dx, z); };
      const auto along_z = [&](double dz) { return silo.density(x, z + dz); };
      const double rho = silo.density(x, z);
      const double scale = 1e-8 * spots.drift_speed() * rho;
      const double rho_x = d1(along_x, 1e-3);
      const double rho_z = d1(along_z, 1e-3);
      // d_z rho = (Ls/2) Laplacian rho
      EXPECT_NEAR(spots.drift_speed() * rho_z, D * (d2(along_x, 2e-2) + d2(along_z, 2e-2)), scale) << x << " " << z;
      // v = J_z = (Ls/dt) rho - D rho_z and u*_x = D rho_x
      EXPECT_NEAR(silo.downward_velocity(x, z), spots.drift_speed() * rho - D * rho_z, scale) << x << " " << z;
      EXPECT_NEAR(silo.horizontal_velocity(x, z), D * rho_x, scale) << x << " " << z;
      // div u* = d_x u*_x - d_z v = 0: the mean flow is incompressible.
      const double div = d1([&](double dx) { return silo.horizontal_velocity(x + dx, z); }, 1e-3) -
                         d1([&](double dz) { return silo.downward_velocity(x, z + dz); }, 1e-3);
      EXPECT_NEAR(div, 0.0, scale) << x << " " << z;
    }
  }
  // Reflecting walls: no horizontal flux at x = +-L. Unit discharge at every height.
  EXPECT_NEAR(silo.horizontal_velocity(40.0, 5.0), 0.0, 1e-15);
  EXPECT_NEAR(silo.horizontal_velocity(-40.0, 5.0), 0.0, 1e-15);
  for (double z : {0.5, 5.0, 50.0}) {
    std::vector<double> edges;
    for (int i = 0; i <= 80; ++i) edges.push_back(-40.0 + i);
    double total = 0.0;
    for (double v : silo.bin_velocities(edges, z)) total += v;
    EXPECT_NEAR(total, 1.0, 1e-13);
  }
  // Just above the floor the flux is the orifice's: 1/(2a) inside, 0 outside, approached as z -> 0.
  EXPECT_NEAR(silo.bin_velocity(-1.0, 1.0, 1e-3), 1.0 / 6.0, 1e-3);
  EXPECT_NEAR(silo.bin_velocity(10.0, 12.0, 1e-3), 0.0, 1e-6);
}

TEST(SiloPrediction, DefaultsGiveTheThesisWidthLine) {
  const sfr::SiloPrediction prediction = sfr::silo_prediction({});
  ASSERT_EQ(prediction.heights.size(), 2u);
  EXPECT_NEAR(prediction.drift_direction.x(), 0.0, 1e-15);
  EXPECT_NEAR(prediction.drift_direction.y(), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(prediction.params.influence.sw, 1.0);
  EXPECT_DOUBLE_EQ(prediction.width2_slope_theory, 4.0);
  EXPECT_DOUBLE_EQ(prediction.width2_intercept_theory, 4.0);  // a^2/3 + sw^2
  ASSERT_TRUE(prediction.width2_line.has_value());
  // Exact up to the side-wall term at +-75 d (2.7e-4 d^2 at z = 30 d), i.e. 1.4e-5 in the slope.
  EXPECT_NEAR(prediction.width2_line->slope, 4.0, 3e-5);
  EXPECT_NEAR(prediction.width2_line->intercept, 4.0, 3e-4);
  EXPECT_NEAR(prediction.width2_line_raw->intercept, 3.0, 3e-4);
  for (const auto& h : prediction.heights) {
    ASSERT_EQ(h.raw.size(), 150u);
    EXPECT_DOUBLE_EQ(h.raw.position.front(), -74.5);
    EXPECT_EQ(h.raw.coordinate, "x");
    EXPECT_NEAR(h.width2, h.width2_raw + 1.0, 1e-12);
    // Bin means about x = 0 overestimate W^2 by h^2/12 (h = 1 d), as DEM bins do.
    EXPECT_NEAR(h.binned.width2, h.width2 + 1.0 / 12.0, 1e-3);
    EXPECT_NEAR(h.binned.total, 1.0, 1e-12);
    EXPECT_TRUE(h.gaussian.converged);
    EXPECT_NEAR(h.gaussian.centre, 0.0, 1e-8);
  }
}

TEST(SiloPrediction, EveryDriftRuleGivesTheVerticalDriftItNeeds) {
  for (auto rule : {sfr::DriftRule::slip_projection, sfr::DriftRule::principal_axis, sfr::DriftRule::stress_squared,
                    sfr::DriftRule::cross_paired}) {
    sfr::SiloParams p;
    p.drift.rule = rule;
    p.drift.imbalance_force = sfr::ImbalanceForce::shear_traction;
    p.heights = {20.0};
    const sfr::SiloPrediction prediction = sfr::silo_prediction(p);
    EXPECT_FALSE(prediction.width2_line.has_value());
    EXPECT_NEAR(prediction.heights[0].width2_raw, 83.0, 1e-4);
  }
}

TEST(SiloPrediction, ParabolicEquationKeepsTheSameWidthLine) {
  sfr::SiloParams p;
  p.equation = sfr::SiloEquation::parabolic;
  p.orifice_half_width = 0.0;
  const sfr::SiloPrediction prediction = sfr::silo_prediction(p);
  EXPECT_NEAR(prediction.heights[0].width2_raw, 40.0, 1e-10);
  EXPECT_NEAR(prediction.heights[1].width2_raw, 120.0, 1e-8);
  // With a point orifice the parabolic profile is Gaussian: the fit recovers W^2 + sw^2 up to the
  // binning (+h^2/12 on the variance of bin means).
  EXPECT_NEAR(prediction.heights[1].gaussian.variance, 121.0 + 1.0 / 12.0, 1e-3);
}

}  // namespace
