#pragma once
// Spot drift and diffusion from a limit-state stress (docs/physics/sfr.md §3.3, §3.4).
//
//     |D1| = Ls/dt,   D2 = (Ls^2 / 2dt) I        (both exactly as in the thesis; do not "fix" the 1/2)
//
// The drift direction is provisional (S1) and selectable. The imbalance force felt by a fluidising spot is
//     F ~ f - grad p               (imbalance_force = deviatoric, default)
//     F ~ f - cos^2(phi) grad p    (imbalance_force = shear_traction)
// the particle displacement is G = M F, with M set by the drift rule (options.hpp), and the spot steps the
// opposite way: D1 = -(Ls/dt) G/|G|. Where |G| is negligible against the forces it comes from, the
// direction is undefined: D1 = 0 there (pure diffusion) and the point is flagged.
#include "sfr/mohr_coulomb.hpp"
#include "sfr/options.hpp"
#include "sfr/stress_field.hpp"

#include <Eigen/Core>

namespace sfr {

struct DriftOptions {
  DriftRule rule = DriftRule::slip_projection;
  ImbalanceForce imbalance_force = ImbalanceForce::deviatoric;
  // |G| below this fraction of |f| + |grad p| counts as undefined (near-hydrostatic states).
  double undefined_tolerance = 1e-10;
};

// Spot size and step time; dt cancels from every normalised prediction (the model is rate-independent).
struct SpotCoefficients {
  double Ls = 4.0;  // spot size (d)
  double dt = 1.0;  // spot step time (tau)

  double drift_speed() const { return Ls / dt; }                  // |D1|
  double diffusivity() const { return Ls * Ls / (2.0 * dt); }     // D, with D2 = D I
  double drift_diffusion_length() const { return Ls / 2.0; }      // D / |D1|
};

// The unnormalised imbalance force direction F for the chosen option.
Eigen::Vector2d imbalance_force(const Eigen::Vector2d& body_force, const Eigen::Vector2d& pressure_gradient,
                                double phi, ImbalanceForce option);

// The matrix M of G = M F for the chosen rule, at major principal angle psi.
Eigen::Matrix2d displacement_operator(double psi, double phi, DriftRule rule);

struct DriftDirection {
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();  // unit vector of D1, zero where undefined
  bool defined = false;
};

// d_hat = D1/|D1| at one point.
DriftDirection drift_direction(const SokolovskiiStress& stress, double phi, const Eigen::Vector2d& pressure_gradient,
                               const Eigen::Vector2d& body_force, const DriftOptions& options);

// The drift field D1(x) of a stress field (which must outlive it).
class DriftField {
 public:
  DriftField(const StressField& stress, SpotCoefficients spots, DriftOptions options)
      : stress_(&stress), spots_(spots), options_(options) {}

  DriftDirection direction(const Eigen::Vector2d& x) const;
  Eigen::Vector2d drift(const Eigen::Vector2d& x) const { return spots_.drift_speed() * direction(x).direction; }

  const SpotCoefficients& spots() const { return spots_; }
  const DriftOptions& options() const { return options_; }

 private:
  const StressField* stress_;
  SpotCoefficients spots_;
  DriftOptions options_;
};

}  // namespace sfr
