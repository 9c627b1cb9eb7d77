#pragma once
// DEM against SFR for a silo run, like for like: the SFR profiles in the DEM's bins at the DEM's
// heights, both normalised to unit flux, widths and Gaussian fits taken the same way.
#include "io/config.hpp"
#include "sfr/profile.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sfrdem::scenarios {

struct SiloMeasurement {
  double half_width;          // walls at x = +-L
  double orifice_half_width;  // a
  double bed_height;          // free surface for the stress field
  std::vector<double> heights;
  std::vector<sfr::Profile> profiles;                    // v_down per height, pooled
  std::vector<std::vector<sfr::Profile>> block_profiles; // [height][block]
};

nlohmann::json compare_silo(const io::Config& config, const SiloMeasurement& dem, const std::string& dir);

}  // namespace sfrdem::scenarios
