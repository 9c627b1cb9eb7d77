#pragma once
// The SFR prediction for the wide silo, end to end (docs/physics/sfr.md §4): stress, drift (checked to be uniform and
// vertical for the chosen rule), spot density, binned downward-velocity profiles at the requested heights
// (raw and smoothed), their mean-square widths and the line W^2(z) = intercept + slope z.
#include "sfr/drift.hpp"
#include "sfr/influence.hpp"
#include "sfr/options.hpp"
#include "sfr/profile.hpp"
#include "sfr/profile_fits.hpp"

#include <Eigen/Core>

#include <limits>
#include <optional>
#include <vector>

namespace sfr {

struct SiloParams {
  double phi_deg = 25.0;
  double Ls = 4.0;
  double dt = 1.0;
  double orifice_half_width = 3.0;      // a; 0 is a point orifice
  double wall_half_width = 75.0;        // L: reflecting side walls at x = +-L
  double free_surface_height = 62.2;    // z_s of the stress field; heights must lie below it
  std::vector<double> heights{10.0, 30.0};
  double x_bin = 1.0;                   // bin width of the profiles; must divide 2L
  SiloEquation equation = SiloEquation::full;
  DriftOptions drift;
  InfluenceOptions influence;
};

// Throws ParameterError naming the parameter (phi_deg, Ls, dt, orifice_half_width, wall_half_width,
// free_surface_height, heights, x_bin, sw, cutoff, disc_diameter).
void validate(const SiloParams& params);
SiloParams resolve(const SiloParams& params);

struct SiloHeightPrediction {
  double z = 0.0;
  Profile raw;       // bin means of v_down/Q, no smoothing (1/d)
  Profile smoothed;  // bin means of (w * u*)_down / Q
  double width2_raw = 0.0;  // exact W^2 of the raw velocity (d^2)
  double width2 = 0.0;      // exact W^2 of the smoothed velocity
  MeanSquareWidth binned_raw;  // W^2 estimated from the binned profile about x = 0, as from DEM bins
  MeanSquareWidth binned;
  GaussianFit gaussian;        // fit to the smoothed profile
};

struct SiloPrediction {
  SiloParams params;  // resolved
  Eigen::Vector2d drift_direction = Eigen::Vector2d::UnitY();  // (x, z) components; +e_z
  std::vector<SiloHeightPrediction> heights;
  // W^2 against z over the requested heights (absent with a single height).
  std::optional<LineFit> width2_line;         // smoothed, exact widths
  std::optional<LineFit> width2_line_raw;     // raw, exact widths
  std::optional<LineFit> width2_line_binned;  // smoothed, binned widths
  double width2_slope_theory = 0.0;      // Ls
  double width2_intercept_theory = 0.0;  // a^2/3 + x-variance of w
};

SiloPrediction silo_prediction(const SiloParams& params);

}  // namespace sfr
