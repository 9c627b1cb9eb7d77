#pragma once
// Mohr-Coulomb limit-state stress in Sokolovskii variables (docs/physics/sfr.md §2).
//
// Plane strain, compression-positive stress sigma (the thesis' Cauchy stress is T = -sigma):
//     sigma = p [ I + sin(phi) N(psi) ],   N(psi) = [[cos 2psi, sin 2psi], [sin 2psi, -cos 2psi]]
// p is the mean in-plane pressure and psi the angle from the first axis to the major (most compressive)
// principal direction, defined modulo pi. Angles are in radians throughout the library.
#include <Eigen/Core>

namespace sfr {

struct SokolovskiiStress {
  double p = 0.0;    // mean pressure (1/2) tr sigma, > 0
  double psi = 0.0;  // angle of the major principal stress from the first axis (rad)
};

// N(psi): the traceless unit-amplitude orientation tensor of the deviatoric stress.
Eigen::Matrix2d orientation_tensor(double psi);

// sigma = p (I + sin(phi) N(psi)), compression positive.
Eigen::Matrix2d limit_state_stress(const SokolovskiiStress& stress, double phi);

// The Mohr circle of any symmetric 2x2 stress: centre p, radius, and the major principal angle psi in
// [0, pi). A stress at incipient yield has radius = p sin(phi).
struct MohrCircle {
  double centre = 0.0;
  double radius = 0.0;
  double psi = 0.0;
};
MohrCircle mohr_circle(const Eigen::Matrix2d& sigma);

// radius - centre*sin(phi): zero at incipient yield, negative below it. Equivalent to the tensor form
// |T_0|/sqrt(2) - p sin(phi) of the thesis.
double yield_residual(const Eigen::Matrix2d& sigma, double phi);

// The two slip (characteristic) directions, at +-(pi/4 - phi/2) from the major principal axis.
struct SlipDirections {
  Eigen::Vector2d alpha;  // (cos(psi+eps), sin(psi+eps))
  Eigen::Vector2d beta;   // (cos(psi-eps), sin(psi-eps))
};
SlipDirections slip_directions(double psi, double phi);

// Normal and shear traction on the plane with unit normal n (compression-positive normal traction; the
// shear is the component along n rotated by +90 degrees).
struct PlaneTraction {
  double normal = 0.0;
  double shear = 0.0;
};
PlaneTraction plane_traction(const Eigen::Matrix2d& sigma, const Eigen::Vector2d& normal);

}  // namespace sfr
