#include "sfr/couette_stress.hpp"

#include "sfr/parameter_error.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace sfr {

namespace {

double log_g(double x, double s) { return s * std::log(std::tan(x)) + std::log(std::sin(2.0 * x)); }

}  // namespace

CouetteStress::CouetteStress(double phi, double r_in) : phi_(phi), s_(std::sin(phi)), r_in_(r_in) {
  if (!(phi > 0.0 && phi < std::numbers::pi / 2.0)) {
    throw ParameterError("phi", std::string("must lie in (0, pi/2) rad, got ") + format_number(phi));
  }
  if (!(r_in > 0.0) || !std::isfinite(r_in)) {
    throw ParameterError("r_in", std::string("must be positive, got ") + format_number(r_in));
  }
  psi_wall_ = std::numbers::pi / 4.0 + phi / 2.0;
  // tan psi*_w = (1+s)/cos phi and sin 2psi*_w = cos phi (docs/physics/sfr.md §5.4), written exactly.
  log_g_wall_ = s_ * std::log((1.0 + s_) / std::cos(phi)) + std::log(std::cos(phi));
}

double CouetteStress::psi_star(double r) const {
  if (!(r >= r_in_)) {
    throw std::domain_error(std::string("CouetteStress: no limit-state solution for r = ") + format_number(r) +
                            " below the rough wall r_in = " + format_number(r_in_));
  }
  if (r == r_in_) return psi_wall_;
  const double target = log_g_wall_ - 2.0 * std::log(r / r_in_);
  // Near the wall ln g = ln g_w - 2 (psi*_w - psi*)^2 + ..., so the root sits about sqrt(ln(r/r_in)) below
  // psi*_w; far away ln g ~ (1+s) ln x + ln 2. Start from whichever estimate is smaller (both overshoot
  // towards the wall) and keep a bracket so that the Newton iteration cannot leave (0, psi*_w).
  double lo = 0.0;
  double hi = psi_wall_;
  const double near_wall = psi_wall_ - std::sqrt(std::log(r / r_in_));
  const double far_field = std::exp((target - std::log(2.0)) / (1.0 + s_));
  double x = std::min(near_wall > 0.0 ? near_wall : far_field, far_field);
  x = std::min(std::max(x, 1e-300), psi_wall_);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double h = log_g(x, s_) - target;
    if (std::abs(h) <= 2.0 * std::numeric_limits<double>::epsilon() * (1.0 + std::abs(target))) return x;
    if (h > 0.0) {
      hi = x;
    } else {
      lo = x;
    }
    const double slope = 2.0 * (s_ + std::cos(2.0 * x)) / std::sin(2.0 * x);
    double next = x - h / slope;
    if (!(next > lo && next < hi) || !std::isfinite(next)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 4.0 * std::numeric_limits<double>::epsilon() * x) return next;
    x = next;
  }
  return x;
}

double CouetteStress::radius(double psi_star) const {
  if (!(psi_star > 0.0 && psi_star <= psi_wall_)) {
    throw std::domain_error(std::string("CouetteStress: psi* = ") + format_number(psi_star) + " outside (0, psi*_w]");
  }
  return r_in_ * std::exp(0.5 * (log_g_wall_ - log_g(psi_star, s_)));
}

double CouetteStress::pressure_at_angle(double psi_star) const {
  return std::pow(std::tan(psi_star) / std::tan(psi_wall_), s_);
}

double CouetteStress::pressure(double r) const { return pressure_at_angle(psi_star(r)); }

double CouetteStress::psi_star_derivative(double r) const {
  const double x = psi_star(r);
  return -std::sin(2.0 * x) / (r * (std::cos(2.0 * x) + s_));
}

double CouetteStress::pressure_derivative(double r) const {
  const double x = psi_star(r);
  return -2.0 * s_ * pressure_at_angle(x) / (r * (std::cos(2.0 * x) + s_));
}

double CouetteStress::radius_derivative(double psi_star) const {
  return -radius(psi_star) * (s_ + std::cos(2.0 * psi_star)) / std::sin(2.0 * psi_star);
}

PolarStress CouetteStress::at(double r) const {
  PolarStress out;
  out.psi_star = psi_star(r);
  out.p = pressure_at_angle(out.psi_star);
  out.sigma_rr = out.p * (1.0 + s_ * std::cos(2.0 * out.psi_star));
  out.sigma_tt = out.p * (1.0 - s_ * std::cos(2.0 * out.psi_star));
  out.sigma_rt = out.p * s_ * std::sin(2.0 * out.psi_star);
  return out;
}

SokolovskiiStress CouetteStressField::stress(const Eigen::Vector2d& x) const {
  const double r = x.norm();
  const double theta = std::atan2(x.y(), x.x());
  const double psi_star = stress_.psi_star(r);
  return {stress_.pressure_at_angle(psi_star), theta + psi_star};
}

Eigen::Vector2d CouetteStressField::pressure_gradient(const Eigen::Vector2d& x) const {
  const double r = x.norm();
  return stress_.pressure_derivative(r) * x / r;
}

}  // namespace sfr
