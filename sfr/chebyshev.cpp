#include "sfr/chebyshev.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sfr {

namespace {

double clenshaw(const std::vector<double>& c, double t) {
  double b1 = 0.0;
  double b2 = 0.0;
  for (std::size_t k = c.size(); k-- > 1;) {
    const double b0 = 2.0 * t * b1 - b2 + c[k];
    b2 = b1;
    b1 = b0;
  }
  return t * b1 - b2 + (c.empty() ? 0.0 : c[0]);
}

}  // namespace

std::vector<double> ChebyshevSeries::lobatto_points(double a, double b, std::size_t n) {
  std::vector<double> x(n + 1);
  for (std::size_t j = 0; j <= n; ++j) {
    x[j] = 0.5 * (a + b) + 0.5 * (b - a) * std::cos(std::numbers::pi * static_cast<double>(j) / static_cast<double>(n));
  }
  x.front() = b;
  x.back() = a;
  return x;
}

ChebyshevSeries::ChebyshevSeries(double a, double b, const std::vector<double>& values) : a_(a), b_(b) {
  if (values.size() < 2) throw std::invalid_argument("ChebyshevSeries: need at least two values");
  const std::size_t n = values.size() - 1;
  coefficients_.assign(n + 1, 0.0);
  // Discrete cosine transform of type I (direct sum; n stays in the hundreds).
  for (std::size_t k = 0; k <= n; ++k) {
    double sum = 0.0;
    for (std::size_t j = 0; j <= n; ++j) {
      const double weight = (j == 0 || j == n) ? 0.5 : 1.0;
      sum += weight * values[j] *
             std::cos(std::numbers::pi * static_cast<double>(k * j % (2 * n)) / static_cast<double>(n));
    }
    coefficients_[k] = 2.0 * sum / static_cast<double>(n);
  }
  coefficients_[0] *= 0.5;
  coefficients_[n] *= 0.5;
  // Derivative series: c'_{k-1} = c'_{k+1} + 2k c_k, scaled by 2/(b-a).
  derivative_coefficients_.assign(n + 1, 0.0);
  for (std::size_t k = n; k-- > 0;) {
    const double next = k + 2 <= n ? derivative_coefficients_[k + 2] : 0.0;
    derivative_coefficients_[k] = next + 2.0 * static_cast<double>(k + 1) * coefficients_[k + 1];
  }
  derivative_coefficients_[0] *= 0.5;
  for (double& c : derivative_coefficients_) c *= 2.0 / (b - a);
}

ChebyshevSeries ChebyshevSeries::adaptive(
    const std::function<std::vector<double>(const std::vector<double>&)>& f, double a, double b, double tolerance,
    std::size_t initial_degree, std::size_t max_degree) {
  std::size_t n = std::max<std::size_t>(initial_degree, 4);
  for (;;) {
    ChebyshevSeries series(a, b, f(lobatto_points(a, b, n)));
    if (series.tail() <= tolerance || 2 * n > max_degree) return series;
    n *= 2;
  }
}

double ChebyshevSeries::tail() const {
  if (coefficients_.empty()) return 0.0;
  double largest = 0.0;
  for (double c : coefficients_) largest = std::max(largest, std::abs(c));
  if (largest == 0.0) return 0.0;
  const std::size_t count = std::min<std::size_t>(4, coefficients_.size());
  double trailing = 0.0;
  for (std::size_t k = coefficients_.size() - count; k < coefficients_.size(); ++k) {
    trailing = std::max(trailing, std::abs(coefficients_[k]));
  }
  return trailing / largest;
}

double ChebyshevSeries::operator()(double x) const {
  const double t = std::clamp((2.0 * x - a_ - b_) / (b_ - a_), -1.0, 1.0);
  return clenshaw(coefficients_, t);
}

double ChebyshevSeries::derivative(double x) const {
  const double t = std::clamp((2.0 * x - a_ - b_) / (b_ - a_), -1.0, 1.0);
  return clenshaw(derivative_coefficients_, t);
}

}  // namespace sfr
