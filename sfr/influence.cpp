#include "sfr/influence.hpp"

#include "sfr/bessel.hpp"
#include "sfr/parameter_error.hpp"
#include "sfr/quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sfr {

namespace {

constexpr double pi = std::numbers::pi;
// exp(-40): beyond sqrt(80) sw the untruncated Gaussian is negligible against any velocity we resolve.
const double untruncated_support = std::sqrt(80.0);

}  // namespace

InfluenceFunction::InfluenceFunction(InfluenceKind kind, double sw, double cutoff, double radius)
    : kind_(kind), sw_(sw), cutoff_(cutoff), radius_(radius), normalisation_(1.0) {
  if (kind == InfluenceKind::gaussian && std::isfinite(cutoff)) normalisation_ = -std::expm1(-0.5 * cutoff * cutoff);
}

InfluenceFunction InfluenceFunction::gaussian(double sw, double cutoff) {
  if (!(sw > 0.0) || !std::isfinite(sw)) throw ParameterError("sw", std::string("must be positive, got ") + format_number(sw));
  if (!(cutoff > 0.0)) {
    throw ParameterError("cutoff", std::string("must be positive (in units of sw; inf for no truncation), got ") +
                                       format_number(cutoff));
  }
  return {InfluenceKind::gaussian, sw, cutoff, std::isfinite(cutoff) ? cutoff * sw : untruncated_support * sw};
}

InfluenceFunction InfluenceFunction::disc(double diameter) {
  if (!(diameter > 0.0) || !std::isfinite(diameter)) {
    throw ParameterError("disc_diameter", std::string("must be positive, got ") + format_number(diameter));
  }
  return {InfluenceKind::disc, 0.0, 0.0, 0.5 * diameter};
}

InfluenceFunction InfluenceFunction::from_options(const InfluenceOptions& options, double Ls) {
  if (options.kind == InfluenceKind::disc) {
    return disc(std::isnan(options.disc_diameter) ? Ls : options.disc_diameter);
  }
  return gaussian(std::isnan(options.sw) ? Ls / 4.0 : options.sw, options.cutoff);
}

double InfluenceFunction::weight(double distance) const {
  if (distance > radius_) return 0.0;
  if (kind_ == InfluenceKind::disc) return 1.0 / (pi * radius_ * radius_);
  return std::exp(-0.5 * distance * distance / (sw_ * sw_)) / (2.0 * pi * sw_ * sw_ * normalisation_);
}

double InfluenceFunction::support_radius() const { return radius_; }

double InfluenceFunction::x_variance() const {
  if (kind_ == InfluenceKind::disc) return 0.25 * radius_ * radius_;
  if (!std::isfinite(cutoff_)) return sw_ * sw_;
  // <x^2> = <rho^2>/2 over the truncated profile: sw^2 (1 - (1+U) e^-U) / (1 - e^-U), U = cutoff^2/2.
  const double u = 0.5 * cutoff_ * cutoff_;
  return sw_ * sw_ * (1.0 - (1.0 + u) * std::exp(-u)) / normalisation_;
}

double InfluenceFunction::fourier(double kappa) const {
  kappa = std::abs(kappa);
  if (kappa == 0.0) return 1.0;
  if (kind_ == InfluenceKind::disc) {
    const double x = kappa * radius_;
    return 2.0 * std::cyl_bessel_j(1.0, x) / x;
  }
  if (!std::isfinite(cutoff_)) return std::exp(-0.5 * kappa * kappa * sw_ * sw_);
  // Hankel transform of the truncated profile: (1/Z) Integral_0^c t exp(-t^2/2) J0(kappa sw t) dt.
  const double a = kappa * sw_;
  const auto integrand = [a](double t) { return t * std::exp(-0.5 * t * t) * std::cyl_bessel_j(0.0, a * t); };
  const std::size_t pieces = 4 + static_cast<std::size_t>(a * cutoff_ / pi);
  return integrate(integrand, 0.0, cutoff_, 16, pieces) / normalisation_;
}

double InfluenceFunction::azimuthal_kernel(double r, double r_prime) const {
  if (!(r > 0.0) || !(r_prime > 0.0)) return 0.0;
  const double gap = r - r_prime;
  if (std::abs(gap) >= radius_) return 0.0;
  if (kind_ == InfluenceKind::disc) {
    // (1/(pi R^2)) r' Integral over the arc inside the disc of cos(theta) = 2 r' sin(theta_m) / (pi R^2).
    const double sum = r + r_prime;
    if (sum <= radius_) return 0.0;  // the whole circle lies inside the disc: cos(theta) averages to zero
    const double sin_theta =
        std::sqrt((radius_ * radius_ - gap * gap) * (sum * sum - radius_ * radius_)) / (2.0 * r * r_prime);
    return 2.0 * r_prime * sin_theta / (pi * radius_ * radius_);
  }
  const double x = r * r_prime / (sw_ * sw_);
  const double radial = std::exp(-0.5 * gap * gap / (sw_ * sw_));
  double angular;  // Integral over the arc inside the support of exp(-x (1 - cos theta)) cos(theta)
  const double half_sine_squared =
      std::isfinite(cutoff_) ? (radius_ * radius_ - gap * gap) / (4.0 * r * r_prime) : 2.0;
  if (half_sine_squared >= 1.0) {
    angular = 2.0 * pi * bessel_i1e(x);
  } else if (half_sine_squared < 0.5) {
    // u = sin(theta/2): 1 - cos(theta) = 2u^2, and the integrand is smooth on [0, u_m].
    const double u_max = std::sqrt(half_sine_squared);
    const auto integrand = [x](double u) {
      return std::exp(-2.0 * x * u * u) * (1.0 - 2.0 * u * u) / std::sqrt(1.0 - u * u);
    };
    angular = 4.0 * integrate(integrand, 0.0, u_max, 24);
  } else {
    const double theta_max = 2.0 * std::asin(std::sqrt(half_sine_squared));
    const auto integrand = [x](double theta) { return std::exp(-x * (1.0 - std::cos(theta))) * std::cos(theta); };
    angular = 2.0 * integrate(integrand, 0.0, theta_max, 24, 4);
  }
  return r_prime * radial * angular / (2.0 * pi * sw_ * sw_ * normalisation_);
}

double InfluenceFunction::smooth_azimuthal(const std::function<double(double)>& u, double r,
                                           const std::vector<double>& breakpoints,
                                           const std::vector<double>& square_root_points) const {
  const double lo = std::max(0.0, r - radius_);
  const double hi = r + radius_;
  const bool truncated = kind_ == InfluenceKind::disc || std::isfinite(cutoff_);
  std::vector<double> cuts{lo, hi};
  for (double b : breakpoints) {
    if (b > lo && b < hi) cuts.push_back(b);
  }
  for (double b : square_root_points) {
    if (b > lo && b < hi) cuts.push_back(b);
  }
  // Where the support first contains the whole circle of radius r' the kernel has a kink.
  if (truncated && radius_ - r > lo && radius_ - r < hi) cuts.push_back(radius_ - r);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());

  const auto is_square_root_point = [&](double x) {
    return std::find(square_root_points.begin(), square_root_points.end(), x) != square_root_points.end();
  };
  const double piece_length = kind_ == InfluenceKind::disc ? 0.25 * radius_ : sw_;
  const auto integrand = [&](double r_prime) { return azimuthal_kernel(r, r_prime) * u(r_prime); };
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double a = cuts[k];
    const double b = cuts[k + 1];
    // A truncated kernel vanishes like a square root at the edge of its support.
    const Endpoint left = (is_square_root_point(a) || (truncated && a == r - radius_)) ? Endpoint::square_root
                                                                                       : Endpoint::smooth;
    const Endpoint right = (truncated && b == hi) ? Endpoint::square_root : Endpoint::smooth;
    const auto pieces = static_cast<std::size_t>(std::ceil((b - a) / piece_length));
    sum += integrate(integrand, a, b, 16, std::max<std::size_t>(pieces, 1), left, right);
  }
  return sum;
}

}  // namespace sfr
