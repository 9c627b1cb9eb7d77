#include "measure/replicas.hpp"

#include <cmath>
#include <stdexcept>

namespace sfrdem::measure {

namespace {

// Regularised upper incomplete gamma Q(a, x): the series for x < a + 1, Legendre's continued fraction
// (evaluated by the modified Lentz method) beyond.
double upper_incomplete_gamma(double a, double x) {
  if (x <= 0.0) return 1.0;
  const double log_prefactor = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 1000 && std::abs(term) > 1e-16 * std::abs(sum); ++n) {
      term *= x / (a + n);
      sum += term;
    }
    return std::max(0.0, 1.0 - sum * std::exp(log_prefactor));
  }
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int n = 1; n < 1000; ++n) {
    const double an = -n * (n - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1.0) < 1e-16) break;
  }
  return std::exp(log_prefactor) * h;
}

}  // namespace

double chi2_upper_tail(double x, int k) {
  if (k < 1) throw std::invalid_argument("chi2_upper_tail: needs at least one degree of freedom");
  return upper_incomplete_gamma(0.5 * k, 0.5 * x);
}

ReplicaEstimate combine_replicas(const std::vector<double>& values, const std::vector<double>& errors) {
  if (values.size() != errors.size()) throw std::invalid_argument("combine_replicas: one error per value");
  std::vector<double> x, s;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (std::isfinite(values[i]) && std::isfinite(errors[i]) && errors[i] > 0.0) {
      x.push_back(values[i]);
      s.push_back(errors[i]);
    }
  if (x.empty()) throw std::invalid_argument("combine_replicas: no replica has a value with a positive error");
  ReplicaEstimate e;
  const int r = static_cast<int>(x.size());
  e.replicas = r;
  double variance_sum = 0.0;
  for (int i = 0; i < r; ++i) {
    e.mean += x[i] / r;
    variance_sum += s[i] * s[i];
  }
  e.within_error = std::sqrt(variance_sum) / r;
  e.scatter_error = NAN;
  if (r > 1) {
    double spread = 0.0;
    for (int i = 0; i < r; ++i) {
      spread += (x[i] - e.mean) * (x[i] - e.mean);
      e.chi2 += (x[i] - e.mean) * (x[i] - e.mean) / (s[i] * s[i]);
    }
    e.scatter_error = std::sqrt(spread / (r - 1) / r);
    e.birge_ratio = std::sqrt(e.chi2 / (r - 1));
    e.consistency_p = chi2_upper_tail(e.chi2, r - 1);
  }
  e.standard_error = e.within_error * std::max(1.0, e.birge_ratio);
  return e;
}

}  // namespace sfrdem::measure
