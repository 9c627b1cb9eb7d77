#pragma once
// Gauss-Legendre rules and the composite integration the smoothing and Couette code share.
#include <cstddef>
#include <vector>

namespace sfr {

struct GaussLegendreRule {
  std::vector<double> nodes;    // on [-1, 1]
  std::vector<double> weights;
};

// The n-point rule (n >= 1), computed once per n and cached; thread-safe.
const GaussLegendreRule& gauss_legendre(std::size_t n);

// How a piecewise-smooth integrand behaves at the ends of an interval. A square-root endpoint (like
// sqrt(x - a), or a kernel vanishing as a square root) is removed by x = a + (b-a) t^2.
enum class Endpoint { smooth, square_root };

// Integral of f over [a, b] with an n-point rule on each of `pieces` equal sub-intervals; a square-root
// end is handled on the sub-interval that touches it.
template <class Function>
double integrate(const Function& f, double a, double b, std::size_t n, std::size_t pieces = 1,
                 Endpoint left = Endpoint::smooth, Endpoint right = Endpoint::smooth);

}  // namespace sfr

#include "sfr/quadrature_impl.hpp"
