#pragma once
// Template part of quadrature.hpp.
#include <cmath>

namespace sfr {

namespace detail {

template <class Function>
double integrate_piece(const Function& f, double a, double b, const GaussLegendreRule& rule, Endpoint left,
                       Endpoint right) {
  const double length = b - a;
  double sum = 0.0;
  if (left == Endpoint::square_root && right == Endpoint::square_root) {
    const double middle = 0.5 * (a + b);
    return integrate_piece(f, a, middle, rule, left, Endpoint::smooth) +
           integrate_piece(f, middle, b, rule, Endpoint::smooth, right);
  }
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
    const double t = 0.5 * (rule.nodes[i] + 1.0);  // in [0, 1]
    const double w = 0.5 * rule.weights[i];
    if (left == Endpoint::square_root) {
      sum += w * 2.0 * t * length * f(a + length * t * t);
    } else if (right == Endpoint::square_root) {
      sum += w * 2.0 * t * length * f(b - length * t * t);
    } else {
      sum += w * length * f(a + length * t);
    }
  }
  return sum;
}

}  // namespace detail

template <class Function>
double integrate(const Function& f, double a, double b, std::size_t n, std::size_t pieces, Endpoint left,
                 Endpoint right) {
  if (!(b > a)) return 0.0;
  if (pieces == 0) pieces = 1;
  const GaussLegendreRule& rule = gauss_legendre(n);
  const double width = (b - a) / static_cast<double>(pieces);
  double sum = 0.0;
  for (std::size_t k = 0; k < pieces; ++k) {
    const double lo = a + width * static_cast<double>(k);
    const double hi = k + 1 == pieces ? b : lo + width;
    sum += detail::integrate_piece(f, lo, hi, rule, k == 0 ? left : Endpoint::smooth,
                                   k + 1 == pieces ? right : Endpoint::smooth);
  }
  return sum;
}

}  // namespace sfr
