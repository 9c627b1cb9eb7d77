#include "sfr/mohr_coulomb.hpp"

#include <cmath>
#include <numbers>

namespace sfr {

Eigen::Matrix2d orientation_tensor(double psi) {
  const double c = std::cos(2.0 * psi);
  const double s = std::sin(2.0 * psi);
  Eigen::Matrix2d n;
  n << c, s, s, -c;
  return n;
}

Eigen::Matrix2d limit_state_stress(const SokolovskiiStress& stress, double phi) {
  return stress.p * (Eigen::Matrix2d::Identity() + std::sin(phi) * orientation_tensor(stress.psi));
}

MohrCircle mohr_circle(const Eigen::Matrix2d& sigma) {
  const double centre = 0.5 * (sigma(0, 0) + sigma(1, 1));
  const double half_difference = 0.5 * (sigma(0, 0) - sigma(1, 1));
  const double shear = 0.5 * (sigma(0, 1) + sigma(1, 0));
  MohrCircle circle;
  circle.centre = centre;
  circle.radius = std::hypot(half_difference, shear);
  // tan 2psi = 2 sigma_xz / (sigma_xx - sigma_zz), with the branch that makes psi the major axis.
  double psi = 0.5 * std::atan2(shear, half_difference);
  if (psi < 0.0) psi += std::numbers::pi;
  circle.psi = psi;
  return circle;
}

double yield_residual(const Eigen::Matrix2d& sigma, double phi) {
  const MohrCircle circle = mohr_circle(sigma);
  return circle.radius - circle.centre * std::sin(phi);
}

SlipDirections slip_directions(double psi, double phi) {
  const double eps = std::numbers::pi / 4.0 - phi / 2.0;
  return {Eigen::Vector2d(std::cos(psi + eps), std::sin(psi + eps)),
          Eigen::Vector2d(std::cos(psi - eps), std::sin(psi - eps))};
}

PlaneTraction plane_traction(const Eigen::Matrix2d& sigma, const Eigen::Vector2d& normal) {
  const Eigen::Vector2d traction = sigma * normal;
  const Eigen::Vector2d tangent(-normal.y(), normal.x());
  return {traction.dot(normal), traction.dot(tangent)};
}

}  // namespace sfr
