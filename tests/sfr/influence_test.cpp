// The influence function and its exact reductions (docs/physics/sfr.md §3.5, §5.7, §7). Quadratures are of smooth
// integrands at 16-24 Gauss points per piece, accurate to ~1e-13; tolerances leave a factor 10-100.
#include "sfr/bessel.hpp"
#include "sfr/influence.hpp"
#include "sfr/parameter_error.hpp"
#include "sfr/quadrature.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

constexpr double pi = std::numbers::pi;

std::vector<sfr::InfluenceFunction> kernels() {
  return {sfr::InfluenceFunction::gaussian(1.0, std::numeric_limits<double>::infinity()),
          sfr::InfluenceFunction::gaussian(0.8, 4.0), sfr::InfluenceFunction::gaussian(1.5, 2.5),
          sfr::InfluenceFunction::disc(4.0)};
}

TEST(Bessel, ScaledI1MatchesTheStandardLibraryAndItsAsymptote) {
  for (double x : {0.0, 1e-8, 0.3, 1.0, 5.0, 12.0, 19.99, 20.01, 35.0, 100.0, 400.0, 700.0}) {
    const double reference = std::cyl_bessel_i(1.0, x) * std::exp(-x);
    EXPECT_NEAR(sfr::bessel_i1e(x), reference, 2e-15 * std::max(reference, 1e-300) + 1e-300) << x;
  }
  // Beyond the range of exp(x): the leading asymptotic term with its first correction -3/(8x).
  const double x = 1600.0;
  EXPECT_NEAR(sfr::bessel_i1e(x) * std::sqrt(2.0 * pi * x), 1.0 - 3.0 / (8.0 * x), 1e-7);
}

TEST(Influence, KernelsHaveUnitMassAndTheirStatedVariance) {
  for (const auto& w : kernels()) {
    const double radius = w.support_radius();
    const auto mass = sfr::integrate([&](double rho) { return 2.0 * pi * rho * w.weight(rho); }, 0.0, radius, 24, 16);
    const auto second = sfr::integrate([&](double rho) { return pi * rho * rho * rho * w.weight(rho); }, 0.0, radius, 24, 16);
    EXPECT_NEAR(mass, 1.0, 1e-12);
    EXPECT_NEAR(second, w.x_variance(), 1e-12);  // <x^2> = <rho^2>/2
  }
  EXPECT_DOUBLE_EQ(sfr::InfluenceFunction::gaussian(1.2, std::numeric_limits<double>::infinity()).x_variance(), 1.44);
  EXPECT_DOUBLE_EQ(sfr::InfluenceFunction::disc(4.0).x_variance(), 1.0);  // R^2/4
}

TEST(Influence, FourierTransformMatchesItsHankelIntegral) {
  for (const auto& w : kernels()) {
    for (double kappa : {0.0, 0.2, 1.0, 2.5, 6.0}) {
      const double radius = w.support_radius();
      const auto hankel = sfr::integrate(
          [&](double rho) { return 2.0 * pi * rho * w.weight(rho) * std::cyl_bessel_j(0.0, kappa * rho); }, 0.0,
          radius, 24, 32);
      EXPECT_NEAR(w.fourier(kappa), hankel, 1e-12) << kappa;
    }
    // Small kappa: 1 - kappa^2 <x^2> / 2.
    const double kappa = 1e-4;
    EXPECT_NEAR((1.0 - w.fourier(kappa)) / (0.5 * kappa * kappa), w.x_variance(), 1e-6);
  }
}

TEST(Influence, AzimuthalKernelReproducesARigidRotation) {
  // Smoothing a linear field with a normalised isotropic kernel returns it unchanged: omega r stays
  // omega r. This checks the exact radial kernels (I1e, truncated arc, disc chord) and their quadrature.
  for (const auto& w : kernels()) {
    for (double r : {5.0, 40.0, 61.3}) {
      const double smoothed = w.smooth_azimuthal([](double r_prime) { return r_prime; }, r, {}, {});
      EXPECT_NEAR(smoothed, r, 1e-12 * r) << r;
    }
  }
}

TEST(Influence, AzimuthalKernelMatchesABruteForcePlaneConvolution) {
  // u = w * u* evaluated as a 2D integral over the kernel's support around x = (r, 0), against the radial
  // reduction, for a smooth azimuthal field u*_theta(r') = r'^2 exp(-r'/5).
  const auto field = [](double r_prime) { return r_prime * r_prime * std::exp(-r_prime / 5.0); };
  for (const auto& w : {sfr::InfluenceFunction::gaussian(1.0, 4.0), sfr::InfluenceFunction::gaussian(1.3, 3.0),
                        sfr::InfluenceFunction::disc(4.0)}) {
    const double r = 7.0;
    const double radius = w.support_radius();
    // Polar coordinates (rho, alpha) about x; the tangential component at x is e_y.
    const double brute = sfr::integrate(
        [&](double rho) {
          return rho * w.weight(rho) *
                 sfr::integrate(
                     [&](double alpha) {
                       const double px = r + rho * std::cos(alpha);
                       const double py = rho * std::sin(alpha);
                       const double rp = std::hypot(px, py);
                       return field(rp) * px / rp;  // (u*_theta e_theta(x')) . e_y
                     },
                     0.0, 2.0 * pi, 24, 8);
        },
        0.0, radius, 24, 8);
    EXPECT_NEAR(w.smooth_azimuthal(field, r, {}, {}), brute, 1e-11 * brute);
  }
}

TEST(Influence, RejectsBadParameters) {
  EXPECT_THROW(sfr::InfluenceFunction::gaussian(0.0, 4.0), sfr::ParameterError);
  EXPECT_THROW(sfr::InfluenceFunction::gaussian(1.0, -1.0), sfr::ParameterError);
  EXPECT_THROW(sfr::InfluenceFunction::disc(-2.0), sfr::ParameterError);
  const auto w = sfr::InfluenceFunction::from_options({}, 4.0);
  EXPECT_EQ(w.kind(), sfr::InfluenceKind::gaussian);
  EXPECT_DOUBLE_EQ(w.sw(), 1.0);  // Ls/4
  sfr::InfluenceOptions disc;
  disc.kind = sfr::InfluenceKind::disc;
  EXPECT_DOUBLE_EQ(sfr::InfluenceFunction::from_options(disc, 4.0).diameter(), 4.0);  // Ls
}

}  // namespace
