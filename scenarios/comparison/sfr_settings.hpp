#pragma once
// The SFR side of a scene: the material and model options (sfr.*) every silo and Couette run is
// compared with, defaults from the thesis (Ls = 4 d, phi = 25 deg, chosen, not fitted).
#include "io/config.hpp"
#include "io/schema.hpp"
#include "sfr/couette_prediction.hpp"
#include "sfr/silo_prediction.hpp"

namespace sfrdem::scenarios {

io::Schema sfr_schema();
// The options recorded with every comparison.
nlohmann::json sfr_options_json(const io::Config& config);
sfr::DriftOptions drift_options(const io::Config& config);
sfr::InfluenceOptions influence_options(const io::Config& config);

}  // namespace sfrdem::scenarios
