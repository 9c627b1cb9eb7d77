#pragma once
// The raw velocity u*_theta over the whole plane for spots that overlap the Couette walls, under the two
// hypotheses of docs/physics/sfr.md §5.7 (formalised there; provisional, S3), and its smoothing u = w * u*.
// Velocities are normalised by the inner wall speed v_w = omega r_in; V is the rigid velocity of the
// nearer wall (omega r' inside and next to the inner wall, 0 at the fixed outer wall).
//   H1: u* = V wherever r' < r_in + R_o or r' > r_out - R_o (the wall interiors included); in between
//       u* = A U(r') with A chosen for continuity at r_in + R_o.
//   H2: u* = V inside the walls only (r' < r_in, r' > r_out); in the gap u* = U(r').
#include "sfr/couette_spot_density.hpp"
#include "sfr/influence.hpp"
#include "sfr/options.hpp"

#include <vector>

namespace sfr {

class CouetteWallModel {
 public:
  // overlap = R_o, the distance at which a spot overlaps a wall (0 <= R_o < (r_out - r_in)/2).
  CouetteWallModel(const CouetteSpotDensity& density, double r_out, WallHypothesis hypothesis, double overlap);

  // u*_theta(r') / v_w for any r' >= 0.
  double raw(double r_prime) const;
  // u_theta(r) / v_w after smoothing with w.
  double smoothed(const InfluenceFunction& influence, double r) const;

  WallHypothesis hypothesis() const { return hypothesis_; }
  double continuity_constant() const { return amplitude_; }  // A (H1); 1 for H2

 private:
  const CouetteSpotDensity* density_;
  double r_in_;
  double r_out_;
  WallHypothesis hypothesis_;
  double inner_edge_;  // below it u* is the inner wall's rigid rotation
  double outer_edge_;  // above it u* = 0
  double amplitude_;
  std::vector<double> breakpoints_;
  std::vector<double> square_root_points_;
};

}  // namespace sfr
