#pragma once
// DEM against SFR for a Couette run, like for like: the SFR profile sampled at the DEM's bin
// centres, fitted over the same window, to the same velocity quantity (dem.md D9, sfr.md S4).
#include "io/config.hpp"
#include "sfr/profile.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sfrdem::scenarios {

struct CouetteMeasurement {
  double r_in, r_out;
  double fit_lo, fit_hi;
  sfr::Profile linear;                      // v_theta / v_w, pooled over the window
  std::vector<sfr::Profile> block_linear;   // one per time block
};

// Writes comparison.json fields into `out` and the overlaid profiles to dir/comparison_profiles.csv.
nlohmann::json compare_couette(const io::Config& config, const CouetteMeasurement& dem, const std::string& dir);

// The near-wall flat stretch of a profile: how far the bulk exponential (fitted over the window) has
// to be pushed out from the wall to meet the value at the first bin (0 for a pure exponential).
double flat_stretch(const sfr::Profile& linear, double fit_lo, double fit_hi);

}  // namespace sfrdem::scenarios
