#include "sfr/couette_spot_density.hpp"

#include "sfr/parameter_error.hpp"
#include "sfr/quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sfr {

CouetteSpotDensity::CouetteSpotDensity(const CouetteStress& stress, double r_max, SpotCoefficients spots,
                                       DriftOptions options)
    : stress_(stress), r_max_(r_max), spots_(spots), options_(options) {
  if (!(spots.Ls > 0.0) || !std::isfinite(spots.Ls)) {
    throw ParameterError("Ls", std::string("must be positive, got ") + format_number(spots.Ls));
  }
  if (!(r_max > stress.inner_radius())) {
    throw ParameterError("r_out", std::string("must exceed r_in = ") + format_number(stress.inner_radius()) + ", got " +
                                      format_number(r_max));
  }
  if (!(std::abs(direction_at_angle(stress.wall_angle()).y()) > 1e-12)) {
    throw std::domain_error(std::string("CouetteSpotDensity: drift rule ") + to_string(options.rule) +
                            " gives no azimuthal drift at the inner wall, so it cannot drive the flow");
  }

  const double s_max = std::sqrt(r_max - stress.inner_radius());
  const double r_in = stress.inner_radius();
  const double factor = 2.0 / spots.Ls;
  const GaussLegendreRule& rule = gauss_legendre(16);
  for (std::size_t degree = 24;; degree *= 2) {
    const std::vector<double> nodes = ChebyshevSeries::lobatto_points(0.0, s_max, degree);
    // Nodes run from s_max down to 0; accumulate outward from the wall, i.e. from the back.
    std::vector<double> psi(nodes.size());
    std::vector<double> log_rho(nodes.size());
    double previous_psi = stress.wall_angle();
    double accumulated = 0.0;
    for (std::size_t k = nodes.size(); k-- > 0;) {
      const double s = nodes[k];
      const double current_psi = s == 0.0 ? stress.wall_angle() : stress.psi_star(r_in + s * s);
      // d(ln rho)/dpsi* = (2/Ls) d_r(psi*) dr/dpsi*: regular at the wall, where dr/dpsi* = 0.
      double piece = 0.0;
      const double half = 0.5 * (current_psi - previous_psi);
      const double middle = 0.5 * (current_psi + previous_psi);
      for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        const double x = middle + half * rule.nodes[i];
        piece += rule.weights[i] * direction_at_angle(x).x() * stress.radius_derivative(x);
      }
      accumulated += factor * half * piece;
      psi[k] = current_psi;
      log_rho[k] = accumulated;
      previous_psi = current_psi;
    }
    psi_series_ = ChebyshevSeries(0.0, s_max, psi);
    log_density_series_ = ChebyshevSeries(0.0, s_max, log_rho);
    // Both series reach their rounding floor (~1e-15 of the largest coefficient) near degree 32.
    if ((psi_series_.tail() < 1e-13 && log_density_series_.tail() < 1e-13) || degree >= 512) break;
  }
  // Normalise with the series' own wall values, so that rho(r_in) = rho_in and U(r_in) = 1 exactly.
  log_density_wall_ = log_density_series_(0.0);
  wall_azimuthal_drift_ = direction_at_angle(psi_series_(0.0)).y();
}

Eigen::Vector2d CouetteSpotDensity::direction_at_angle(double psi_star) const {
  // Local frame at theta = 0 (e_r = e_x, e_theta = e_y). There is no body force and p decreases outward;
  // with f = 0 only the direction of grad p matters, and its magnitude diverges at the rough wall, so
  // the unit vector -e_r is passed.
  const DriftDirection d = sfr::drift_direction({1.0, psi_star}, stress_.friction_angle(), Eigen::Vector2d(-1.0, 0.0),
                                                Eigen::Vector2d::Zero(), options_);
  return d.direction;
}

double CouetteSpotDensity::variable(double r) const {
  if (!(r >= stress_.inner_radius() - 1e-12 && r <= r_max_ + 1e-12)) {
    throw std::domain_error(std::string("CouetteSpotDensity: r = ") + format_number(r) + " outside [" +
                            format_number(stress_.inner_radius()) + ", " + format_number(r_max_) + "]");
  }
  return std::sqrt(std::max(0.0, r - stress_.inner_radius()));
}

double CouetteSpotDensity::psi_star(double r) const { return psi_series_(variable(r)); }

Eigen::Vector2d CouetteSpotDensity::drift_direction(double r) const { return direction_at_angle(psi_star(r)); }

double CouetteSpotDensity::tilt(double r) const {
  const Eigen::Vector2d d = drift_direction(r);
  return std::atan2(-d.y(), -d.x());
}

double CouetteSpotDensity::log_density(double r) const {
  return log_density_series_(variable(r)) - log_density_wall_;
}

double CouetteSpotDensity::velocity(double r) const {
  const double s = variable(r);
  const double azimuthal = direction_at_angle(psi_series_(s)).y();
  return azimuthal / wall_azimuthal_drift_ * std::exp(log_density_series_(s) - log_density_wall_);
}

}  // namespace sfr
