#pragma once
// Spot density, drift and raw particle velocity of the annular Couette cell (docs/physics/sfr.md §5.5, §5.6).
//
// Both walls are impermeable and the problem is radially symmetric, so the radial spot flux vanishes
// everywhere: (Ls/dt) d_r rho = (Ls^2/2dt) rho', hence
//     ln(rho/rho_in) = (2/Ls) Integral_{r_in}^{r} d_r dr',     u*_theta = -(Ls/dt) d_theta rho,
// with d = (d_r, d_theta) the unit drift direction of the chosen rule. The normalised raw velocity is
//     U(r) = u*_theta(r) / u*_theta(r_in).
// The drift direction follows from the stress through the general rule of drift.hpp.
//
// psi*(r) has a square-root singularity at the rough wall, so the integral is taken with psi* as the
// variable (dr = r'(psi*) dpsi* is regular there) and both psi* and ln rho are represented as Chebyshev
// series in s = sqrt(r - r_in), in which they are analytic. Evaluation is then exact to ~1e-13.
#include "sfr/chebyshev.hpp"
#include "sfr/couette_stress.hpp"
#include "sfr/drift.hpp"

#include <Eigen/Core>

namespace sfr {

class CouetteSpotDensity {
 public:
  // Valid for r_in <= r <= r_max.
  CouetteSpotDensity(const CouetteStress& stress, double r_max, SpotCoefficients spots, DriftOptions options);

  double psi_star(double r) const;
  // Unit drift direction (d_r, d_theta) in the local polar frame.
  Eigen::Vector2d drift_direction(double r) const;
  // Angle of the drift from -e_r, positive when it tilts against the inner wall's motion (towards -theta);
  // equals phi at a fully rough wall for the default rule.
  double tilt(double r) const;
  double log_density(double r) const;  // ln(rho / rho_in)
  double velocity(double r) const;     // U(r), the raw normalised azimuthal velocity, U(r_in) = 1

  double inner_radius() const { return stress_.inner_radius(); }
  double outer_limit() const { return r_max_; }
  const CouetteStress& stress() const { return stress_; }
  const SpotCoefficients& spots() const { return spots_; }
  const DriftOptions& drift_options() const { return options_; }

 private:
  Eigen::Vector2d direction_at_angle(double psi_star) const;
  double variable(double r) const;  // s = sqrt(r - r_in)

  CouetteStress stress_;
  double r_max_;
  SpotCoefficients spots_;
  DriftOptions options_;
  double wall_azimuthal_drift_ = 0.0;
  double log_density_wall_ = 0.0;
  ChebyshevSeries psi_series_;
  ChebyshevSeries log_density_series_;
};

}  // namespace sfr
