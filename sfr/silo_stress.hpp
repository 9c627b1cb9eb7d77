#pragma once
// Limit-state stress of a wide, flat-bottomed silo with smooth vertical walls (docs/physics/sfr.md §4.1, S5).
// Coordinates (x, z), z up, floor at z = 0, free surface at z = z_s; stress unit gamma*d with gamma the
// bulk weight density (so gamma = 1 by default). Valid for z <= z_s.
//     psi = pi/2,  p(z) = gamma (z_s - z) / (1 + sin phi)
// The major principal stress is vertical, sigma_zz = gamma (z_s - z), there is no shear on the walls and
// the slip lines form a uniform diagonal lattice at +-(pi/4 - phi/2) from the vertical.
#include "sfr/stress_field.hpp"

namespace sfr {

class SiloStress final : public StressField {
 public:
  SiloStress(double phi, double free_surface_height, double weight_density = 1.0);

  double friction_angle() const override { return phi_; }
  SokolovskiiStress stress(const Eigen::Vector2d& x) const override;
  Eigen::Vector2d pressure_gradient(const Eigen::Vector2d& x) const override;
  Eigen::Vector2d body_force(const Eigen::Vector2d& x) const override;

  double free_surface_height() const { return free_surface_height_; }

 private:
  double phi_;
  double free_surface_height_;
  double weight_density_;
};

}  // namespace sfr
