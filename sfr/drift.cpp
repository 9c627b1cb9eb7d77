#include "sfr/drift.hpp"

#include <cmath>

namespace sfr {

Eigen::Vector2d imbalance_force(const Eigen::Vector2d& body_force, const Eigen::Vector2d& pressure_gradient,
                                double phi, ImbalanceForce option) {
  switch (option) {
    case ImbalanceForce::deviatoric:
      // F = delta_phi cot(phi) (f - grad p): the load the deviatoric stress carried (docs/physics/sfr.md §3.4 a).
      return body_force - pressure_gradient;
    case ImbalanceForce::shear_traction: {
      // Only the shear traction on the slip-line faces is released (docs/physics/sfr.md §3.4, alternative B).
      const double c = std::cos(phi);
      return body_force - c * c * pressure_gradient;
    }
  }
  return body_force - pressure_gradient;
}

Eigen::Matrix2d displacement_operator(double psi, double phi, DriftRule rule) {
  const double s = std::sin(phi);
  const Eigen::Matrix2d identity = Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d n = orientation_tensor(psi);
  switch (rule) {
    case DriftRule::slip_projection:
      // alpha alpha^T + beta beta^T = I + s N = sigma/p (docs/physics/sfr.md §2.3).
      return identity + s * n;
    case DriftRule::principal_axis: {
      const Eigen::Vector2d major(std::cos(psi), std::sin(psi));
      return major * major.transpose();
    }
    case DriftRule::stress_squared: {
      const Eigen::Matrix2d m = identity + s * n;
      return m * m;
    }
    case DriftRule::cross_paired:
      // alpha beta^T + beta alpha^T = s I + N for the slip directions of mohr_coulomb.hpp; unlike the other
      // rules this one depends on the relative orientation of the two slip directions.
      return s * identity + n;
  }
  return identity + s * n;
}

DriftDirection drift_direction(const SokolovskiiStress& stress, double phi, const Eigen::Vector2d& pressure_gradient,
                               const Eigen::Vector2d& body_force, const DriftOptions& options) {
  const Eigen::Vector2d force = imbalance_force(body_force, pressure_gradient, phi, options.imbalance_force);
  const Eigen::Vector2d displacement = displacement_operator(stress.psi, phi, options.rule) * force;
  const double scale = body_force.norm() + pressure_gradient.norm();
  const double magnitude = displacement.norm();
  DriftDirection out;
  if (!(magnitude > options.undefined_tolerance * scale) || !std::isfinite(magnitude)) return out;
  out.direction = -displacement / magnitude;
  out.defined = true;
  return out;
}

DriftDirection DriftField::direction(const Eigen::Vector2d& x) const {
  return drift_direction(stress_->stress(x), stress_->friction_angle(), stress_->pressure_gradient(x),
                         stress_->body_force(x), options_);
}

}  // namespace sfr
