#pragma once
// DEM against SFR for a silo run, like for like: the SFR profiles in the DEM's bins at the DEM's
// heights, both normalised to unit flux, widths and Gaussian fits taken the same way.
#include "io/config.hpp"
#include "sfr/profile.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace sfrdem::scenarios {

struct SiloMeasurement {
  double half_width;          // walls at x = +-L
  double orifice_half_width;  // a
  double bed_height;          // free surface for the stress field
  std::vector<double> heights;
  std::vector<bool> in_width_line;     // per height: whether W^2(z) is fitted through it
  std::vector<sfr::Profile> profiles;  // v_down per height, pooled over the window, with per-bin errors
  int blocks = 1;                      // fine time blocks of the window
  // v_down at a height pooled without the blocks [first, last).
  std::function<sfr::Profile(std::size_t height, int first, int last)> profile_without;
};

// The comparison.json fields; the overlaid profiles go to dir/comparison_profiles.csv. Every DEM
// number (W^2 per height, its line against z, the Gaussian variances) carries its blocked-jackknife
// error (scenarios/comparison/uncertainty_json.hpp); the line's error comes from refitting it with
// every height's profile re-pooled at once, so the heights' correlation is kept.
nlohmann::json compare_silo(const io::Config& config, const SiloMeasurement& dem, const std::string& dir);

}  // namespace sfrdem::scenarios
