#pragma once
// One radial or horizontal profile, as the DEM probes measure it and as the SFR predicts it.
// Both sides use this type so that a comparison needs no conversion.
#include <string>
#include <vector>

namespace sfr {

struct Profile {
  std::string coordinate;          // name of the abscissa: "x" (silo) or "r" (Couette), in d
  std::string quantity;            // what `value` holds, e.g. "v_down", "v_theta/v_w", "omega/omega_w"
  std::vector<double> position;    // bin centres or sample points
  std::vector<double> value;       // the profile
  std::vector<double> uncertainty; // one standard error per point; empty when not known (predictions)
  std::vector<double> samples;     // samples per bin (DEM); empty for predictions

  std::size_t size() const { return position.size(); }
};

}  // namespace sfr
