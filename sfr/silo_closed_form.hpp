#pragma once
// Closed forms of the kinematic (parabolic) silo model, b = Ls/2 (docs/physics/sfr.md §4.3, §4.5; thesis eq 6.13):
//     point orifice:   v(x, z) = exp(-x^2 / 4bz) / sqrt(4 pi b z)
//     finite orifice:  v(x, z) = [erf((x+a)/sqrt(4bz)) - erf((x-a)/sqrt(4bz))] / (4a)
// both with unit discharge, and with reflecting side walls at x = +-L by the images
//     v_L(x) = sum_k [ v(x - 4kL) + v(2L - x - 4kL) ].
// They cross-check the spectral solution (silo_solution.hpp), which sums the same images exactly.
namespace sfr {

// a = 0 gives the point orifice. L = infinity gives the unbounded silo.
double parabolic_silo_velocity(double x, double z, double Ls, double orifice_half_width, double wall_half_width);

// The free-space point source of the full equation, rho ~ exp(z/Ls) K0(sqrt(x^2+z^2)/Ls) (unnormalised;
// it solves d_z rho = (Ls/2) Laplacian rho away from the origin, docs/physics/sfr.md §4.3).
double free_space_point_source(double x, double z, double Ls);

}  // namespace sfr
