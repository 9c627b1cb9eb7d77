#include "sfr/bessel.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sfr {

double bessel_i1e(double x) {
  if (x < 0.0) return -bessel_i1e(-x);
  if (x <= 20.0) {
    // Power series I1(x) = sum (x/2)^(2k+1) / (k! (k+1)!): all terms positive, no cancellation.
    const double half = 0.5 * x;
    const double square = half * half;
    double term = half;
    double sum = term;
    for (int k = 1; k < 200; ++k) {
      term *= square / (static_cast<double>(k) * static_cast<double>(k + 1));
      sum += term;
      if (term < 1e-17 * sum) break;
    }
    return sum * std::exp(-x);
  }
  // Hankel asymptotic series: I1e(x) ~ (2 pi x)^(-1/2) sum_k t_k with t_0 = 1 and
  // t_k = -t_{k-1} (4 - (2k-1)^2) / (8 k x). Beyond x = 20 the smallest term is below 1e-17.
  double term = 1.0;
  double sum = 1.0;
  for (int k = 1; k < 60; ++k) {
    const double odd = 2.0 * k - 1.0;
    const double next = -term * (4.0 - odd * odd) / (8.0 * static_cast<double>(k) * x);
    if (std::abs(next) >= std::abs(term)) break;  // the series has started to diverge
    term = next;
    sum += term;
    if (std::abs(term) < 1e-17) break;
  }
  return sum / std::sqrt(2.0 * std::numbers::pi * x);
}

}  // namespace sfr
