// The numerical building blocks: Gauss-Legendre rules, Chebyshev series, Dormand-Prince.
#include "sfr/chebyshev.hpp"
#include "sfr/dormand_prince.hpp"
#include "sfr/quadrature.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

TEST(GaussLegendre, IsExactForPolynomialsOfDegreeTwoNMinusOne) {
  for (std::size_t n : {1u, 2u, 5u, 16u, 24u, 33u}) {
    const auto& rule = sfr::gauss_legendre(n);
    for (std::size_t degree = 0; degree < 2 * n; ++degree) {
      double sum = 0.0;
      for (std::size_t i = 0; i < n; ++i) sum += rule.weights[i] * std::pow(rule.nodes[i], static_cast<double>(degree));
      const double exact = degree % 2 == 1 ? 0.0 : 2.0 / static_cast<double>(degree + 1);
      EXPECT_NEAR(sum, exact, 1e-14) << n << " " << degree;
    }
  }
}

TEST(Quadrature, SquareRootEndpointsAreIntegratedAccurately) {
  // Integral_0^1 sqrt(x) cos(x) dx with the substitution at the left end, and sqrt(1 - x) at the right.
  const double left = sfr::integrate([](double x) { return std::sqrt(x) * std::cos(x); }, 0.0, 1.0, 16, 1,
                                     sfr::Endpoint::square_root);
  const double right = sfr::integrate([](double x) { return std::sqrt(1.0 - x) * std::cos(1.0 - x); }, 0.0, 1.0, 16,
                                      1, sfr::Endpoint::smooth, sfr::Endpoint::square_root);
  const double reference = 0.5312026831; // Integral_0^1 sqrt(x) cos x dx
  EXPECT_NEAR(left, reference, 1e-10);
  EXPECT_NEAR(right, reference, 1e-10);
  EXPECT_NEAR(left, right, 1e-14);
}

TEST(Chebyshev, InterpolatesAnAnalyticFunctionToRounding) {
  const auto f = [](const std::vector<double>& x) {
    std::vector<double> y;
    for (double v : x) y.push_back(std::exp(-v) * std::sin(3.0 * v));
    return y;
  };
  const sfr::ChebyshevSeries series = sfr::ChebyshevSeries::adaptive(f, 0.0, 4.0, 1e-15, 8);
  for (double x = 0.0; x <= 4.0; x += 0.01) {
    EXPECT_NEAR(series(x), std::exp(-x) * std::sin(3.0 * x), 1e-14);
    EXPECT_NEAR(series.derivative(x), std::exp(-x) * (3.0 * std::cos(3.0 * x) - std::sin(3.0 * x)), 1e-11);
  }
}

TEST(DormandPrince, IntegratesTheExponentialToTolerance) {
  const sfr::DormandPrince<2> integrator(1e-11, 1e-14);
  const auto f = [](double, const Eigen::Vector2d& y) { return Eigen::Vector2d(y[1], -y[0]); };
  const auto nodes = integrator.integrate(f, 0.0, Eigen::Vector2d(0.0, 1.0), 10.0, 0.1,
                                          [](double, const Eigen::Vector2d&) { return false; });
  EXPECT_NEAR(nodes.back().t, 10.0, 1e-15);
  EXPECT_NEAR(nodes.back().y[0], std::sin(10.0), 1e-9);
  EXPECT_NEAR(nodes.back().y[1], std::cos(10.0), 1e-9);
  // Backwards, too.
  const auto back = integrator.integrate(f, 0.0, Eigen::Vector2d(0.0, 1.0), -3.0, 0.1,
                                         [](double, const Eigen::Vector2d&) { return false; });
  EXPECT_NEAR(back.back().y[0], std::sin(-3.0), 1e-9);
}

}  // namespace
