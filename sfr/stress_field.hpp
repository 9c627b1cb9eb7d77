#pragma once
// A limit-state stress field over the plane: what the drift rule needs (p, psi, grad p, body force) and
// the static-balance check. Geometries (silo, Couette cell, ...) implement it; the drift rule and the
// general drift-diffusion solver only see this interface, so they are not tied to one geometry.
#include "sfr/mohr_coulomb.hpp"

#include <Eigen/Core>

namespace sfr {

class StressField {
 public:
  virtual ~StressField() = default;

  // Internal friction angle phi (rad).
  virtual double friction_angle() const = 0;
  virtual SokolovskiiStress stress(const Eigen::Vector2d& x) const = 0;
  virtual Eigen::Vector2d pressure_gradient(const Eigen::Vector2d& x) const = 0;
  // Body force per unit volume f, in the stress unit per d (div sigma = f at equilibrium).
  virtual Eigen::Vector2d body_force(const Eigen::Vector2d& x) const = 0;

  Eigen::Matrix2d stress_tensor(const Eigen::Vector2d& x) const {
    return limit_state_stress(stress(x), friction_angle());
  }
};

// div sigma - f at x, by fourth-order central differences with step h: the static-balance residual,
// zero for an exact solution up to O(h^4) truncation and O(eps/h) rounding.
Eigen::Vector2d balance_residual(const StressField& field, const Eigen::Vector2d& x, double h);

// Pressure gradient by fourth-order central differences (a check of pressure_gradient()).
Eigen::Vector2d finite_difference_pressure_gradient(const StressField& field, const Eigen::Vector2d& x,
                                                    double h);

}  // namespace sfr
