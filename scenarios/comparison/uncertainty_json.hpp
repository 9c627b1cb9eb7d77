#pragma once
// How every results file writes a measured error: beside the number, its standard error `key`, and
// `key_plateau` / `key_groups` saying whether the blocked jackknife found its plateau and over how
// many groups of time blocks (measure/blocked_jackknife.hpp). An error without a plateau is a lower
// bound; replicas are then the honest measure.
#include "measure/blocked_jackknife.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace sfrdem::scenarios {

void put_uncertainty(nlohmann::json& into, const std::string& key, const measure::BlockedError& e);

}  // namespace sfrdem::scenarios
