#include "sfr/silo_solution.hpp"

#include "sfr/parameter_error.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sfr {

namespace {

constexpr std::size_t max_modes = 1u << 21;

}  // namespace

SiloSpotSolution::SiloSpotSolution(double wall_half_width, double orifice_half_width, SpotCoefficients spots,
                                   SiloEquation equation)
    : L_(wall_half_width), a_(orifice_half_width), spots_(spots), equation_(equation) {
  if (!(spots.Ls > 0.0) || !std::isfinite(spots.Ls)) {
    throw ParameterError("Ls", std::string("must be positive, got ") + format_number(spots.Ls));
  }
  if (!(wall_half_width > 0.0) || !std::isfinite(wall_half_width)) {
    throw ParameterError("wall_half_width", std::string("must be positive, got ") + format_number(wall_half_width));
  }
  if (!(orifice_half_width >= 0.0 && orifice_half_width < wall_half_width)) {
    throw ParameterError("orifice_half_width", std::string("must lie in [0, L) = [0, ") +
                                                   format_number(wall_half_width) + "), got " +
                                                   format_number(orifice_half_width));
  }
}

double SiloSpotSolution::wavenumber(std::size_t m) const {
  return std::numbers::pi * static_cast<double>(m) / L_;
}

double SiloSpotSolution::orifice_factor(double k) const {
  const double x = k * a_;
  return x == 0.0 ? 1.0 : std::sin(x) / x;
}

double SiloSpotSolution::decay_rate(double k) const {
  const double Ls = spots_.Ls;
  if (equation_ == SiloEquation::parabolic) return -0.5 * Ls * k * k;
  // 1 - sqrt(1 + y) written without cancellation for small y.
  const double y = Ls * Ls * k * k;
  return -y / (Ls * (1.0 + std::sqrt(1.0 + y)));
}

std::size_t SiloSpotSolution::mode_count(double z) const {
  if (!(z > 0.0)) return max_modes;
  // Stop once exp(lambda z) < 1e-18; lambda is monotone in K.
  const double target = std::log(1e-18) / z;  // lambda must fall below this
  double k;
  if (equation_ == SiloEquation::parabolic) {
    k = std::sqrt(-2.0 * target / spots_.Ls);
  } else {
    // lambda = (1 - sqrt(1 + Ls^2 K^2))/Ls = target  =>  sqrt(1 + Ls^2 K^2) = 1 - Ls target
    const double root = 1.0 - spots_.Ls * target;
    k = std::sqrt(root * root - 1.0) / spots_.Ls;
  }
  const double m = std::ceil(k * L_ / std::numbers::pi) + 1.0;
  return m > static_cast<double>(max_modes) ? max_modes : static_cast<std::size_t>(m);
}

template <class Weight>
double SiloSpotSolution::mode_sum(double z, const Weight& weight) const {
  const std::size_t modes = mode_count(z);
  double sum = 0.0;
  for (std::size_t m = 1; m <= modes; ++m) {
    const double k = wavenumber(m);
    const double lambda = decay_rate(k);
    sum += weight(m, k, lambda) * std::exp(lambda * z);
  }
  return sum / L_;
}

double SiloSpotSolution::density(double x, double z) const {
  const double speed = spots_.drift_speed();
  const double diffusivity = spots_.diffusivity();
  // rho_m = v_m / (Ls/dt - D lambda) (full); the kinematic model has v = (Ls/dt) rho.
  const auto weight = [&](std::size_t, double k, double lambda) {
    const double denominator = equation_ == SiloEquation::full ? speed - diffusivity * lambda : speed;
    return orifice_factor(k) * std::cos(k * x) / denominator;
  };
  return 1.0 / (2.0 * L_ * speed) + mode_sum(z, weight);
}

double SiloSpotSolution::downward_velocity(double x, double z) const {
  if (z == 0.0) return std::abs(x) < a_ ? 1.0 / (2.0 * a_) : 0.0;
  const auto weight = [&](std::size_t, double k, double) { return orifice_factor(k) * std::cos(k * x); };
  return 1.0 / (2.0 * L_) + mode_sum(z, weight);
}

double SiloSpotSolution::horizontal_velocity(double x, double z) const {
  const double speed = spots_.drift_speed();
  const double diffusivity = spots_.diffusivity();
  const auto weight = [&](std::size_t, double k, double lambda) {
    const double denominator = equation_ == SiloEquation::full ? speed - diffusivity * lambda : speed;
    return -diffusivity * k * orifice_factor(k) * std::sin(k * x) / denominator;
  };
  return mode_sum(z, weight);
}

double SiloSpotSolution::bin_velocity(double x_lo, double x_hi, double z) const {
  const double width = x_hi - x_lo;
  const auto weight = [&](std::size_t, double k, double) {
    return orifice_factor(k) * (std::sin(k * x_hi) - std::sin(k * x_lo)) / (k * width);
  };
  return 1.0 / (2.0 * L_) + mode_sum(z, weight);
}

double SiloSpotSolution::smoothing_wavenumber(double k, double lambda) const {
  // A mode cos(Kx) e^{lambda z} convolved with an isotropic kernel is multiplied by the kernel's 2D
  // Fourier transform at |(K, -i lambda)| = sqrt(K^2 - lambda^2), real because |lambda| <= K.
  return equation_ == SiloEquation::full ? std::sqrt(std::max(0.0, k * k - lambda * lambda)) : k;
}

double SiloSpotSolution::smoothed_bin_velocity(double x_lo, double x_hi, double z,
                                               const InfluenceFunction& influence) const {
  const double width = x_hi - x_lo;
  const auto weight = [&](std::size_t, double k, double lambda) {
    return influence.fourier(smoothing_wavenumber(k, lambda)) * orifice_factor(k) *
           (std::sin(k * x_hi) - std::sin(k * x_lo)) / (k * width);
  };
  return 1.0 / (2.0 * L_) + mode_sum(z, weight);
}

std::vector<double> SiloSpotSolution::bin_velocities(const std::vector<double>& edges, double z,
                                                     const InfluenceFunction* influence) const {
  if (edges.size() < 2) throw std::invalid_argument("SiloSpotSolution::bin_velocities: needs two edges or more");
  const std::size_t modes = mode_count(z);
  std::vector<double> amplitude(modes + 1, 0.0);
  for (std::size_t m = 1; m <= modes; ++m) {
    const double k = wavenumber(m);
    const double lambda = decay_rate(k);
    const double smoothing = influence ? influence->fourier(smoothing_wavenumber(k, lambda)) : 1.0;
    amplitude[m] = smoothing * orifice_factor(k) * std::exp(lambda * z) / (L_ * k);
  }
  // sin(K_m x) at every edge once; a bin mean is a difference of two of them.
  std::vector<double> at_edge((modes + 1) * edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    for (std::size_t m = 1; m <= modes; ++m) at_edge[e * (modes + 1) + m] = std::sin(wavenumber(m) * edges[e]);
  }
  std::vector<double> out(edges.size() - 1);
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    double sum = 0.0;
    for (std::size_t m = 1; m <= modes; ++m) {
      sum += amplitude[m] * (at_edge[(i + 1) * (modes + 1) + m] - at_edge[i * (modes + 1) + m]);
    }
    out[i] = 1.0 / (2.0 * L_) + sum / (edges[i + 1] - edges[i]);
  }
  return out;
}

double SiloSpotSolution::mean_square_width(double z) const {
  if (z == 0.0) return a_ * a_ / 3.0;
  // Integral_{-L}^{L} x^2 cos(K_m x) dx = 4 L (-1)^m / K_m^2, and Integral v dx = 1.
  const auto weight = [&](std::size_t m, double k, double) {
    return orifice_factor(k) * 4.0 * L_ * (m % 2 == 0 ? 1.0 : -1.0) / (k * k);
  };
  return L_ * L_ / 3.0 + mode_sum(z, weight);
}

double SiloSpotSolution::smoothed_mean_square_width(double z, const InfluenceFunction& influence) const {
  return mean_square_width(z) + influence.x_variance();
}

double SiloSpotSolution::mean_square_width_slope(double z) const {
  const double wall_density = density(L_, z) + density(-L_, z);
  return spots_.Ls - 2.0 * spots_.diffusivity() * L_ * wall_density;
}

}  // namespace sfr
