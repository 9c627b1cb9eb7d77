#include "sfr/silo_stress.hpp"

#include "sfr/parameter_error.hpp"

#include <cmath>
#include <numbers>

namespace sfr {

SiloStress::SiloStress(double phi, double free_surface_height, double weight_density)
    : phi_(phi), free_surface_height_(free_surface_height), weight_density_(weight_density) {
  if (!(phi > 0.0 && phi < std::numbers::pi / 2.0)) {
    throw ParameterError("phi", std::string("must lie in (0, pi/2) rad, got ") + format_number(phi));
  }
  if (!(weight_density > 0.0)) {
    throw ParameterError("weight_density", std::string("must be positive, got ") + format_number(weight_density));
  }
}

SokolovskiiStress SiloStress::stress(const Eigen::Vector2d& x) const {
  return {weight_density_ * (free_surface_height_ - x.y()) / (1.0 + std::sin(phi_)), std::numbers::pi / 2.0};
}

Eigen::Vector2d SiloStress::pressure_gradient(const Eigen::Vector2d&) const {
  return {0.0, -weight_density_ / (1.0 + std::sin(phi_))};
}

Eigen::Vector2d SiloStress::body_force(const Eigen::Vector2d&) const { return {0.0, -weight_density_}; }

}  // namespace sfr
