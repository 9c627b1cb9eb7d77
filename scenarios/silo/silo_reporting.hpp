#pragma once
// What a silo run tells campaigns and studies (scenarios/scene_reporting.hpp): the W^2(z) line, the
// widths per height and the flow rate.
#include "scenarios/scene_reporting.hpp"

namespace sfrdem::scenarios {

SceneReporting silo_reporting();

}  // namespace sfrdem::scenarios
