#pragma once
// DEM against SFR for a Couette run, like for like: the SFR profile sampled at the DEM's bin
// centres, fitted over the same window, to the same velocity quantity (docs/physics/dem.md D9, docs/physics/sfr.md S4).
#include "io/config.hpp"
#include "measure/profile_uncertainty.hpp"
#include "sfr/options.hpp"
#include "sfr/profile.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sfrdem::scenarios {

struct CouetteMeasurement {
  double r_in, r_out;
  double fit_lo, fit_hi;
  sfr::Profile linear;                     // v_theta / v_w, pooled over the window, with per-bin errors
  int blocks = 1;                          // fine time blocks of the window
  measure::ProfileWithout linear_without;  // v_theta / v_w pooled without some of them
};

// The comparison.json fields; the overlaid profiles go to dir/comparison_profiles.csv. The DEM's
// half-widths and near-wall velocity carry blocked-jackknife errors (scenarios/comparison/uncertainty_json.hpp).
nlohmann::json compare_couette(const io::Config& config, const CouetteMeasurement& dem, const std::string& dir);

// The half-width fitted to a profile, NaN where too few points are positive (the noise floor).
double half_width_or_nan(const sfr::Profile& linear, double fit_lo, double fit_hi, sfr::FitQuantity quantity);

// The mean v_theta / v_w over the bins within 2 d of the driven band (r < r_in + 2): the part of the
// profile that the wall's roughness and the contact law shape most.
double near_wall_velocity(const sfr::Profile& linear, double r_in);

// The near-wall flat stretch of a profile: how far the bulk exponential (fitted over the window) has
// to be pushed out from the wall to meet the value at the first bin (0 for a pure exponential).
double flat_stretch(const sfr::Profile& linear, double fit_lo, double fit_hi);

}  // namespace sfrdem::scenarios
