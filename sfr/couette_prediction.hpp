#pragma once
// The SFR prediction for the annular Couette cell, end to end (docs/physics/sfr.md §5): stress, drift, spot density,
// raw profile U(r), both wall hypotheses smoothed by the influence function, and the half-width fits.
// This is what a DEM-SFR comparison calls.
#include "sfr/drift.hpp"
#include "sfr/influence.hpp"
#include "sfr/options.hpp"
#include "sfr/profile.hpp"
#include "sfr/profile_fits.hpp"

#include <limits>
#include <vector>

namespace sfr {

struct CouetteParams {
  double r_in = 40.0;   // rough inner wall, turning in +theta (d)
  double r_out = 60.0;  // rough, fixed outer wall (d)
  double phi_deg = 25.0;
  double Ls = 4.0;
  double dt = 1.0;  // cancels from every normalised result
  DriftOptions drift;
  InfluenceOptions influence;
  double overlap = std::numeric_limits<double>::quiet_NaN();  // R_o of §5.7; NaN: Ls/2
  double sample_spacing = 0.5;  // profile bin width dr: samples at the centres r_in + dr/2, r_in + 3dr/2, ...
  FitWindow fit_window{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  FitQuantity fit_quantity = FitQuantity::linear;
  WallHypothesis wall = WallHypothesis::H1;  // the hypothesis reported by default; both are computed
};

// The thesis windows are 45..58 d for (40, 60) and 35..48 d for (30, 50): they start 5 d beyond the inner
// wall (past the flattened near-wall region) and end 2 d inside the outer wall. The end is also kept
// within 18 d of the inner wall, where the measured velocity is still above the DEM noise floor, so that
// wider cells get a window of the same length: r_in + 5 < r < min(r_in + 18, r_out - 2) (an open window).
FitWindow default_couette_fit_window(double r_in, double r_out);

// Checks every parameter; throws ParameterError naming it (phi_deg, Ls, dt, r_in, r_out, sw, cutoff,
// disc_diameter, overlap, sample_spacing, fit_window).
void validate(const CouetteParams& params);

// The parameters with every NaN default resolved (sw, overlap, fit window); validated.
CouetteParams resolve(const CouetteParams& params);

struct CouetteWallResult {
  WallHypothesis hypothesis = WallHypothesis::H1;
  Profile linear;   // v_theta / v_w
  Profile angular;  // omega / omega_w
  HalfWidthFit fit_linear;
  HalfWidthFit fit_angular;
  double continuity_constant = 1.0;  // A of H1

  const HalfWidthFit& fit(FitQuantity quantity) const {
    return quantity == FitQuantity::linear ? fit_linear : fit_angular;
  }
};

struct CouettePrediction {
  CouetteParams params;  // resolved
  // At the profile points:
  std::vector<double> psi_star;  // rad
  std::vector<double> pressure;  // p / p_in
  std::vector<double> tilt_deg;  // drift tilt from -e_r, against the wall motion
  Profile raw_linear;            // U(r) = u*_theta / u*_theta(r_in), no smoothing
  Profile raw_angular;
  HalfWidthFit raw_fit_linear;
  HalfWidthFit raw_fit_angular;
  CouetteWallResult h1;
  CouetteWallResult h2;

  const CouetteWallResult& chosen() const { return params.wall == WallHypothesis::H1 ? h1 : h2; }
  // The reported half-width: chosen hypothesis, chosen quantity.
  double half_width() const { return chosen().fit(params.fit_quantity).half_width; }
};

// Profiles at the centres of bins of width dr = params.sample_spacing tiling the gap (the DEM probe's
// d/2 bins by default), which the half-width fits use.
CouettePrediction couette_prediction(const CouetteParams& params);
// Profiles at the given radii (e.g. the bin centres of a DEM probe), each in [r_in, r_out].
CouettePrediction couette_prediction(const CouetteParams& params, const std::vector<double>& positions);

}  // namespace sfr
