#pragma once
// Closed-form limit-state stress of the annular Couette cell (docs/physics/sfr.md §5.2-5.4, §7 option 1).
//
// Plane strain, no gravity, radial symmetry: p = p(r), psi = theta + psi*(r) with psi* the angle of the
// major principal stress from e_r. The inner wall (radius r_in) is fully rough and turns in +theta:
//     psi*(r_in) = psi*_w = pi/4 + phi/2,
// and the physical branch has psi* decreasing from psi*_w towards 0 as r grows. The first integrals
//     r^2 g(psi*) = r_in^2 g(psi*_w),   g(x) = tan^s(x) sin(2x),   p / p_in = (tan psi* / tan psi*_w)^s
// (s = sin phi) give the field exactly; psi*(r) is found by safeguarded Newton on ln g, which increases
// monotonically on (0, psi*_w). The stress scale is p(r_in) = 1. For the opposite sense of rotation
// mirror psi* -> -psi*.
#include "sfr/stress_field.hpp"

namespace sfr {

struct PolarStress {
  double p = 0.0;
  double psi_star = 0.0;
  double sigma_rr = 0.0;
  double sigma_tt = 0.0;
  double sigma_rt = 0.0;
};

class CouetteStress {
 public:
  // phi in rad, 0 < phi < pi/2; r_in > 0.
  CouetteStress(double phi, double r_in);

  double friction_angle() const { return phi_; }
  double inner_radius() const { return r_in_; }
  double wall_angle() const { return psi_wall_; }  // psi*_w = pi/4 + phi/2

  // psi*(r) for r >= r_in (throws std::domain_error below r_in, where no solution exists).
  double psi_star(double r) const;
  // The inverse, r(psi*) for psi* in (0, psi*_w].
  double radius(double psi_star) const;
  // p/p_in at r, and as a function of psi*.
  double pressure(double r) const;
  double pressure_at_angle(double psi_star) const;
  // dpsi*/dr and dp/dr; both diverge (to -infinity) at the rough wall.
  double psi_star_derivative(double r) const;
  double pressure_derivative(double r) const;
  // dr/dpsi*, finite everywhere on the branch (zero at the wall).
  double radius_derivative(double psi_star) const;

  PolarStress at(double r) const;

 private:
  double phi_;
  double s_;
  double r_in_;
  double psi_wall_;
  double log_g_wall_;
};

// The Couette stress seen as a Cartesian field in the horizontal plane, centred on the cell axis.
class CouetteStressField final : public StressField {
 public:
  explicit CouetteStressField(CouetteStress stress) : stress_(stress) {}

  double friction_angle() const override { return stress_.friction_angle(); }
  SokolovskiiStress stress(const Eigen::Vector2d& x) const override;
  Eigen::Vector2d pressure_gradient(const Eigen::Vector2d& x) const override;
  Eigen::Vector2d body_force(const Eigen::Vector2d&) const override { return Eigen::Vector2d::Zero(); }

  const CouetteStress& polar() const { return stress_; }

 private:
  CouetteStress stress_;
};

}  // namespace sfr
