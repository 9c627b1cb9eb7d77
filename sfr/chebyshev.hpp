#pragma once
// Chebyshev interpolation on an interval: a smooth function tabulated once at Chebyshev-Lobatto points
// and evaluated anywhere in the interval to near machine precision by Clenshaw's recurrence.
#include <functional>
#include <vector>

namespace sfr {

class ChebyshevSeries {
 public:
  ChebyshevSeries() = default;
  // values[j] = f(x_j) at the Lobatto points x_j = (a+b)/2 + (b-a)/2 cos(pi j / n), j = 0..n.
  ChebyshevSeries(double a, double b, const std::vector<double>& values);

  // The Lobatto points for degree n on [a, b], in the order values[] expects (from b down to a).
  static std::vector<double> lobatto_points(double a, double b, std::size_t n);

  // Builds the interpolant of f, doubling the degree from `initial_degree` until the trailing
  // coefficients fall below `tolerance` times the largest (or `max_degree` is reached).
  static ChebyshevSeries adaptive(const std::function<std::vector<double>(const std::vector<double>&)>& f,
                                  double a, double b, double tolerance, std::size_t initial_degree = 32,
                                  std::size_t max_degree = 1024);

  double operator()(double x) const;
  double derivative(double x) const;
  std::size_t degree() const { return coefficients_.empty() ? 0 : coefficients_.size() - 1; }
  // Size of the last few coefficients relative to the largest: the interpolation error estimate.
  double tail() const;
  double lower() const { return a_; }
  double upper() const { return b_; }

 private:
  double a_ = 0.0;
  double b_ = 1.0;
  std::vector<double> coefficients_;
  std::vector<double> derivative_coefficients_;
};

}  // namespace sfr
