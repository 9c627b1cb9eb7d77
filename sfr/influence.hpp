#pragma once
// The influence function w that spreads a spot's motion over the particles around it (docs/physics/sfr.md §3.5, S2):
//     u(x) = Integral w(|x - x'|) u*(x') dA'
// Gaussian (default): w = exp(-rho^2 / 2 sw^2) / (2 pi sw^2), the plain normalised Gaussian, evaluated
// exactly (cutoff = infinity, the default). A finite cutoff truncates it at cutoff*sw and renormalises it
// to unit mass, so that a uniform field is still left unchanged. The plain Gaussian is the default rather
// than the truncation at 4 sw first proposed for it: the §5.7 values were computed with the untruncated
// kernel, and the truncation (a 3e-4 mass change) was only ever a numerical convenience.
// Disc: uniform over a disc of the given diameter.
//
// Three exact reductions are provided, one per use:
//   * azimuthal_kernel(r, r'): for an axisymmetric azimuthal field u* = u*_theta(r') e_theta,
//         u_theta(r) = Integral_0^inf K(r, r') u*_theta(r') dr'
//     (for the plain Gaussian K = (r'/sw^2) exp(-(r-r')^2/2sw^2) I1e(r r'/sw^2), docs/physics/sfr.md §5.7);
//   * fourier(kappa): the 2D Fourier transform, which multiplies each mode of the silo series;
//   * x_variance(): the variance of one Cartesian component, which smoothing adds to a mean-square width.
#include "sfr/options.hpp"

#include <functional>
#include <limits>
#include <vector>

namespace sfr {

struct InfluenceOptions {
  InfluenceKind kind = InfluenceKind::gaussian;
  double sw = std::numeric_limits<double>::quiet_NaN();             // Gaussian standard deviation; NaN: Ls/4
  double cutoff = std::numeric_limits<double>::infinity();          // Gaussian truncation radius in units of sw
  double disc_diameter = std::numeric_limits<double>::quiet_NaN();  // NaN: Ls
};

class InfluenceFunction {
 public:
  // Resolves the NaN defaults against Ls and validates (throws ParameterError naming sw, cutoff or
  // disc_diameter).
  static InfluenceFunction from_options(const InfluenceOptions& options, double Ls);
  static InfluenceFunction gaussian(double sw, double cutoff);
  static InfluenceFunction disc(double diameter);

  InfluenceKind kind() const { return kind_; }
  // w(rho) with unit mass over the plane.
  double weight(double distance) const;
  // Distance beyond which w vanishes (or is below exp(-40) of its peak for an untruncated Gaussian).
  double support_radius() const;
  double x_variance() const;
  double fourier(double kappa) const;
  double azimuthal_kernel(double r, double r_prime) const;

  double sw() const { return sw_; }          // Gaussian only
  double cutoff() const { return cutoff_; }  // Gaussian only
  double diameter() const { return 2.0 * radius_; }  // disc only

  // Smooths an axisymmetric azimuthal field: u_theta(r) = Integral K(r, r') u(r') dr'. `breakpoints` are
  // radii where u or its slope jumps; `square_root_points` are radii where u behaves like sqrt(r' - c) on
  // the side r' > c (the rough-wall singularity). Exact to quadrature precision (~1e-12).
  double smooth_azimuthal(const std::function<double(double)>& u, double r, const std::vector<double>& breakpoints,
                          const std::vector<double>& square_root_points) const;

 private:
  InfluenceFunction(InfluenceKind kind, double sw, double cutoff, double radius);

  InfluenceKind kind_;
  double sw_;
  double cutoff_;
  double radius_;         // disc radius, or cutoff*sw for the truncated Gaussian
  double normalisation_;  // mass of the truncated Gaussian profile relative to the untruncated one
};

}  // namespace sfr
