#pragma once
// Spot density and particle velocity in a wide silo (docs/physics/sfr.md §4.3-4.5, §7 "silo spectral solver").
//
// The drift is uniform and upward, D1 = (Ls/dt) e_z, so the steady spot density solves
//     full:       d_z rho = (Ls/2) (rho_xx + rho_zz)
//     parabolic:  d_z rho = (Ls/2) rho_xx                     (the kinematic model, z >> Ls)
// on -L < x < L, z > 0, with reflecting side walls (J_x = 0), a floor impermeable except at the orifice
// |x| < a, where the upward spot flux J_z = q(x) is prescribed (uniform, unit total; a = 0 is a point
// orifice), and a bounded solution above. Expanding in the wall modes cos(K_m x), K_m = m pi / L (the
// symmetric half of cos(k (x+L)), k = n pi/2L: the image series of docs/physics/sfr.md §4.5 summed exactly), each mode
// decays as exp(lambda z) with
//     full:      lambda = (1 - sqrt(1 + Ls^2 K^2)) / Ls      (the decaying root)
//     parabolic: lambda = -(Ls/2) K^2
// The downward particle speed is v = -u*_z = J_z, and with unit orifice flux Integral v dx = 1 at every
// height: values are v/Q with Q the discharge per unit length (units 1/d).
#include "sfr/drift.hpp"
#include "sfr/influence.hpp"
#include "sfr/options.hpp"

#include <vector>

namespace sfr {

class SiloSpotSolution {
 public:
  // L = wall_half_width, a = orifice_half_width (0 <= a < L).
  SiloSpotSolution(double wall_half_width, double orifice_half_width, SpotCoefficients spots, SiloEquation equation);

  double density(double x, double z) const;
  double downward_velocity(double x, double z) const;    // v = J_z
  double horizontal_velocity(double x, double z) const;  // u*_x = D d_x rho
  // Mean of v over [x_lo, x_hi] at height z (what a bin of a DEM probe measures).
  double bin_velocity(double x_lo, double x_hi, double z) const;
  // The same after smoothing with w. For the full equation the 2D convolution is exact mode by mode
  // (kappa^2 = K^2 - lambda^2 >= 0); for the parabolic limit only x is smoothed, since its z dependence
  // is slow at the order the approximation keeps.
  double smoothed_bin_velocity(double x_lo, double x_hi, double z, const InfluenceFunction& influence) const;
  // Bin means of v between consecutive `edges` at height z, smoothed when `influence` is given: the
  // profile-at-once form of the two functions above (each mode factor is computed once).
  std::vector<double> bin_velocities(const std::vector<double>& edges, double z,
                                     const InfluenceFunction* influence = nullptr) const;

  // W^2(z) = Integral x^2 v dx / Integral v dx, exactly (from the modes).
  double mean_square_width(double z) const;
  // The same after smoothing: W^2 + the kernel's x-variance (exact away from the side walls, docs/physics/sfr.md §4.5).
  double smoothed_mean_square_width(double z, const InfluenceFunction& influence) const;
  // dW^2/dz = Ls - 2 D L (rho(L) + rho(-L)) / Q: the exact slope including the side-wall term that makes
  // the identity W^2 = W^2(0) + Ls z hold only approximately in a finite silo.
  double mean_square_width_slope(double z) const;

  // The mode decay rate lambda(K) of the chosen equation.
  double decay_rate(double wavenumber) const;
  // Number of modes needed for double precision at height z (> 0).
  std::size_t mode_count(double z) const;

  double wall_half_width() const { return L_; }
  double orifice_half_width() const { return a_; }
  const SpotCoefficients& spots() const { return spots_; }
  SiloEquation equation() const { return equation_; }

 private:
  double wavenumber(std::size_t m) const;
  double orifice_factor(double wavenumber) const;  // Fourier factor of the orifice flux profile
  double smoothing_wavenumber(double wavenumber, double lambda) const;  // kappa of the smoothing factor
  // Sum over modes m >= 1 of (1/L) weight(m, K) e^{lambda z}; the m = 0 term is added by the caller.
  template <class Weight>
  double mode_sum(double z, const Weight& weight) const;

  double L_;
  double a_;
  SpotCoefficients spots_;
  SiloEquation equation_;
};

}  // namespace sfr
